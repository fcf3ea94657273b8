#pragma once

// What the pair loop (PairForceKernel.hpp) reads and writes.

#include "tdem/contact/HertzMindlin.hpp"
#include "tdem/core/Vec3.hpp"

#include <cstddef>
#include <cstdint>

namespace tdem {

/// Three arrays of one vector's components: the chunk's outputs, so that eight entries' x
/// components are one contiguous store.
struct Vec3Columns {
    double* __restrict x;
    double* __restrict y;
    double* __restrict z;
};

/// The particle arrays and list arrays the pair loop reads and writes. Restrict: the outputs
/// (history, force, axis) never alias the inputs. The list arrays (neighbor, history) are indexed
/// by entry, the chunk arrays (owner, force, axis) from the chunk's first entry.
struct PairForceArrays {
    const Vec3* __restrict position;
    const Vec3* __restrict velocity;
    const Vec3* __restrict spin;
    const double* __restrict radius;
    const double* __restrict density; ///< per material [kg/m^3]: m = rho 4/3 pi R^3
    const std::uint16_t* __restrict type;
    const std::uint32_t* __restrict neighbor; ///< entry -> j
    TangentialHistory* __restrict history;
    const std::uint32_t* __restrict owner; ///< chunk entry -> i
    Vec3Columns force;                     ///< chunk entry: force on i
    Vec3Columns axis; ///< chunk entry: n x F_t; a sphere's torque is -R times it
};

/// What the pair loop needs to also write each entry's thermal conductance (ContactConduction):
/// k = g sqrt(radius_factor R* delta), g from a material-pair table (`materials` wide).
struct PairConductionArrays {
    double radius_factor = 0.0;
    const double* __restrict coefficient = nullptr; ///< g per material pair
    std::size_t materials = 0;
    double* __restrict conductance = nullptr; ///< chunk entry [W/K], 0 where the spheres are apart
};

} // namespace tdem
