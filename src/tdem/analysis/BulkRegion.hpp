#pragma once

#include "tdem/core/Particles.hpp"
#include "tdem/core/Vec3.hpp"

namespace tdem {

/// The bulk of a cylindrical bed: what lies at least `margin` from the bottom (z_bottom), the
/// plate (z_top) and the side wall (radius about the vertical axis through axis_x, axis_y), i.e.
/// the cylinder of radius `radius - margin` between z_bottom + margin and z_top - margin. The
/// usual margin is 2R, which removes the ordered layers next to the walls.
struct BulkRegion {
    double z_bottom = 0.0;
    double z_top = 0.0;
    double axis_x = 0.0;
    double axis_y = 0.0;
    double radius = 0.0;
    double margin = 0.0;

    /// Whether a particle centre lies in the bulk.
    bool contains(const Vec3& centre) const noexcept;
    /// Volume of the bulk cylinder [m^3] (0 when the margins leave nothing).
    double volume() const noexcept;
};

/// Volume of the part of a sphere inside the bulk cylinder [m^3]. Exact slab formula for a sphere
/// wholly inside radially; otherwise the integral over z of the area of the sphere's horizontal
/// disc inside the cylinder's (circle-circle lens, analytic), by 20-point Gauss-Legendre between
/// the heights where the lens changes form, with a substitution that smooths its (z - z_k)^(3/2)
/// onsets (relative error below 1e-10).
double sphereVolumeInside(const BulkRegion& region, const Vec3& centre, double radius) noexcept;

/// Solid fraction of the bulk: the volume of all local spheres inside it (partial spheres
/// counted in part) / its volume. Throws tdem::Error when the bulk is empty.
double bulkSolidFraction(const Particles& particles, const BulkRegion& region);

} // namespace tdem
