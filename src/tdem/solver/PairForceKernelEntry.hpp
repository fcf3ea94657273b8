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

/// Where the entry's spheres i and j are and what they weigh, as the loop gathered them.
template <class T>
struct PairEntrySpheres {
    Vec3Of<T> position_i;
    Vec3Of<T> position_j;
    T radius_i;
    T radius_j;
    T density_i; ///< of i's material [kg/m^3]
    T density_j;
};

/// How the spheres move, gathered after pairGeometry has started (see pairGeometry).
template <class T>
struct PairEntryMotion {
    Vec3Of<T> velocity_i;
    Vec3Of<T> velocity_j;
    Vec3Of<T> spin_i;
    Vec3Of<T> spin_j;
};

/// The contact's geometry and effective mass from the spheres' positions, radii and densities.
template <class T>
struct PairEntryGeometry {
    Vec3Of<T> normal;   ///< unit, from j towards i
    T overlap;          ///< < 0 where apart [m]
    T effective_radius; ///< R* [m]
    T effective_mass;   ///< m* [kg]
    T contact_root;     ///< sqrt(R* overlap) [m]; NaN where apart
    decltype(T() < T()) touching;
};

/// What the loop stores of the entry: zeros and a cleared history where the spheres are apart.
template <class T>
struct PairEntryOutput {
    Vec3Of<T> force; ///< on i [N]
    Vec3Of<T> axis;  ///< n x F_t; a sphere's torque is -R times it
    BasicTangentialHistory<T> history;
    T conductance; ///< [W/K]; only with kHeat
};

/// The first half of an entry: two square roots and a division, the start of the entry's longest
/// chain, so the loops call it before they gather the velocities and the history (the processor
/// runs the chain while those loads arrive: the AVX-512 loop is bound by its divider).
template <class T>
[[gnu::always_inline]] inline PairEntryGeometry<T>
pairGeometry(const PairEntrySpheres<T>& p) noexcept {
    using std::sqrt;
    const T& ri = p.radius_i;
    const T& rj = p.radius_j;
    const Vec3Of<T> d = p.position_i - p.position_j;
    const T distance2 = norm2(d);
    const T reach = ri + rj;
    const T distance = sqrt(distance2);
    // One division for 1/distance, R* = ri rj / reach and m* = mi mj / (mi + mj).
    // The masses from the radii (as Particles::massOf: no mass array to gather from).
    const T mi = p.density_i * sphereVolume(ri);
    const T mj = p.density_j * sphereVolume(rj);
    const T mass_sum = mi + mj;
    const T q = T(1.0) / (distance * reach * mass_sum);
    const T overlap = reach - distance;
    const T effective_radius = ri * rj * (distance * mass_sum * q);
    return {d * (reach * mass_sum * q),
            overlap,
            effective_radius,
            mi * mj * (distance * reach * q),
            sqrt(effective_radius * overlap),
            distance2 < reach * reach};
}

/// The second half: Hertz-Mindlin on the entry (`history` its history before the step), and with
/// kHeat its conductance k = g a (ContactConduction's linear law, g = `coefficient`), the contact
/// radius a from the square root the force already took. `Constants` is ContactConstants or the
/// same fields in lanes of T (hertzMindlin).
template <bool kHeat, class T, class Constants>
[[gnu::always_inline]] inline PairEntryOutput<T>
pairEntry(const PairEntryGeometry<T>& g, const PairEntryMotion<T>& m, const T& radius_i,
          const T& radius_j, const Constants& c, const T& coefficient, double sqrt_radius_factor,
          double dt, BasicTangentialHistory<T> history) noexcept {
    const T zero(0.0);
    const Vec3Of<T> zero3{zero, zero, zero};
    const BasicContactKinematics<T> k{g.normal, g.overlap,
                                      contactVelocity(m.velocity_i, m.velocity_j, m.spin_i,
                                                      m.spin_j, radius_i, radius_j, g.normal),
                                      g.effective_radius, g.effective_mass};
    const BasicContactForce<T> f = hertzMindlin(c, k, g.contact_root, dt, history);
    T conductance = zero;
    if constexpr (kHeat) {
        // ConductanceGraph's contact radius a = sqrt(factor R* delta), from the square root
        // the force already took (the same to an ulp or two; NaN where apart, not selected).
        conductance =
            select(g.touching,
                   coefficient * contactRadiusFromRoot(sqrt_radius_factor, g.contact_root), zero);
    }
    // Built whole and returned (no member written afterwards): the loops' copies stay in
    // registers (GCC's scalar replacement gives up on a const aggregate written to).
    return {select(g.touching, f.force, zero3),
            select(g.touching, cross(g.normal, f.tangential), zero3),
            {select(g.touching, history.spring_force, zero3),
             select(g.touching, history.overlap, zero)},
            conductance};
}

} // namespace tdem::detail
