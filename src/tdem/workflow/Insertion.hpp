#pragma once

#include "tdem/core/Particles.hpp"

#include <cstddef>
#include <cstdint>
#include <span>

namespace tdem {

/// A vertical cylinder section to fill: axis at x = y = 0.
struct InsertionRegion {
    double cylinder_radius = 0.0; ///< [m]
    double z_min = 0.0;           ///< lowest sphere centre minus radius [m]
    double z_max = 0.0;           ///< highest sphere centre plus radius [m]
};

/// Appends `count` spheres at seeded uniformly random positions in the region, no two
/// overlapping and none touching the cylinder (random sequential addition: a candidate that
/// overlaps is redrawn). The same seed gives the same bed. Throws tdem::Error naming the
/// numbers when the region is too full to place them (random sequential addition jams near a
/// solid fraction of 0.38).
void insertRandomSpheres(Particles& particles, std::size_t count, double radius,
                         const InsertionRegion& region, std::uint64_t seed,
                         std::uint16_t material = 0, double temperature = 0.0);

/// As above, one sphere per entry of `radii` [m] with the material of the same entry of
/// `materials`, placed in that order (largest first fills a polydisperse region best), each kept
/// off the cylinder by its own radius. With equal radii it draws exactly as the overload above.
void insertRandomSpheres(Particles& particles, std::span<const double> radii,
                         std::span<const std::uint16_t> materials, const InsertionRegion& region,
                         std::uint64_t seed, double temperature = 0.0);

} // namespace tdem
