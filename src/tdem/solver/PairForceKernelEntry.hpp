#pragma once

// What the pair loop computes of one neighbour-list entry, from what it gathered of the entry's
// two spheres: written once for the number type T (core/Simd.hpp), so that the plain loop
// (PairForceKernel.hpp, T = double) and the AVX-512 loop (PairForceKernelAvx512.hpp, T = eight
// lanes) run the same formulas. Each loop only gathers the inputs and stores the outputs.

#include "tdem/contact/HertzMindlin.hpp"
#include "tdem/core/Material.hpp"
#include "tdem/core/Simd.hpp"
#include "tdem/thermal/ContactRadius.hpp"

#include <cmath>

namespace tdem::detail {

/// The entry's spheres i and j as the loop gathered them.
template <class T>
struct PairEntryInput {
    Vec3Of<T> position_i;
    Vec3Of<T> velocity_i;
    Vec3Of<T> spin_i;
    Vec3Of<T> position_j;
    Vec3Of<T> velocity_j;
    Vec3Of<T> spin_j;
    T radius_i;
    T radius_j;
    T density_i; ///< of i's material [kg/m^3]
    T density_j;
};

/// What the loop stores of the entry: zeros and a cleared history where the spheres are apart.
template <class T>
struct PairEntryOutput {
    Vec3Of<T> force; ///< on i [N]
    Vec3Of<T> axis;  ///< n x F_t; a sphere's torque is -R times it
    BasicTangentialHistory<T> history;
    T conductance; ///< [W/K]; only with kHeat
};

/// Hertz-Mindlin on the entry (`history` its history before the step), and with kHeat its
/// conductance k = g a (ContactConduction's linear law, g = `coefficient`), the contact radius a
/// from the square root the force already took. `Constants` is ContactConstants or the same
/// fields in lanes of T (hertzMindlin).
template <bool kHeat, class T, class Constants>
[[gnu::always_inline]] inline PairEntryOutput<T>
pairEntry(const PairEntryInput<T>& p, const Constants& c, const T& coefficient,
          double sqrt_radius_factor, double dt, BasicTangentialHistory<T> history) noexcept {
    using std::sqrt;
    const T zero(0.0);
    const Vec3Of<T> zero3{zero, zero, zero};
    const T& ri = p.radius_i;
    const T& rj = p.radius_j;
    const Vec3Of<T> d = p.position_i - p.position_j;
    const T distance2 = norm2(d);
    const T reach = ri + rj;
    const auto touching = distance2 < reach * reach;
    const T distance = sqrt(distance2);
    // One division for 1/distance, R* = ri rj / reach and m* = mi mj / (mi + mj).
    // The masses from the radii (as Particles::massOf: no mass array to gather from).
    const T mi = p.density_i * sphereVolume(ri);
    const T mj = p.density_j * sphereVolume(rj);
    const T mass_sum = mi + mj;
    const T q = T(1.0) / (distance * reach * mass_sum);
    const Vec3Of<T> normal = d * (reach * mass_sum * q);
    const T r_eff = ri * rj * (distance * mass_sum * q);
    const BasicContactKinematics<T> k{
        normal, reach - distance,
        contactVelocity(p.velocity_i, p.velocity_j, p.spin_i, p.spin_j, ri, rj, normal), r_eff,
        mi * mj * (distance * reach * q)};
    const T contact_root = sqrt(r_eff * k.overlap); // NaN where apart
    const BasicContactForce<T> f = hertzMindlin(c, k, contact_root, dt, history);
    T conductance = zero;
    if constexpr (kHeat) {
        // ConductanceGraph's contact radius a = sqrt(factor R* delta), from the square root
        // the force already took (the same to an ulp or two; NaN where apart, not selected).
        conductance = select(
            touching, coefficient * contactRadiusFromRoot(sqrt_radius_factor, contact_root), zero);
    }
    // Built whole and returned (no member written afterwards): the loops' copies stay in
    // registers (GCC's scalar replacement gives up on a const aggregate written to).
    return {
        select(touching, f.force, zero3),
        select(touching, cross(normal, f.tangential), zero3),
        {select(touching, history.spring_force, zero3), select(touching, history.overlap, zero)},
        conductance};
}

} // namespace tdem::detail
