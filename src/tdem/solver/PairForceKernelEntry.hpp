#pragma once

// What the pair loop computes of one neighbour-list entry: written once for the number type T
// (core/Simd.hpp), so that the plain loop (PairForceKernel.hpp, T = double) and the AVX-512 loop
// (PairForceKernelAvx512.hpp, T = eight lanes) run the same formulas. Each loop supplies only its
// loads and stores (one sphere's values, or eight gathered and transposed).

#include "tdem/contact/HertzMindlin.hpp"
#include "tdem/core/Material.hpp"
#include "tdem/core/Simd.hpp"
#include "tdem/thermal/ContactRadius.hpp"

#include <cmath>

namespace tdem::detail {

/// The per-pair values of an entry that do not come from its spheres' arrays: the masses'
/// densities, the contact constants (ContactConstants or the same fields in lanes of T) and the
/// conductance coefficient g (ignored without kHeat).
template <class T, class Constants>
struct PairEntryMaterials {
    const T& density_i; ///< of i's material [kg/m^3]
    const T& density_j;
    const Constants& constants;
    const T& coefficient;
};

/// One entry (or eight), from `io`, the loop's access to the entry's spheres, history and
/// outputs, and `m`: the force, torque axis, new history and, with kHeat, the conductance, all
/// zero (the history cleared) where the spheres are apart. `io` has radius_i and radius_j and the
/// loads position_i() .. spin_j() and history(), and the stores storeHistory(), storeForce(),
/// storeAxis() and storeConductance(); they are called in the order of the written-out loop of
/// before (positions, the division and the first root, then spins, velocities and history, then
/// the law, then the stores as each output is ready), the order that kept the AVX-512 loop's
/// values in registers and its divider busy.
template <bool kHeat, class T, class Io, class Constants>
[[gnu::always_inline]] inline void pairEntry(Io& io, const PairEntryMaterials<T, Constants>& m,
                                             double sqrt_radius_factor, double dt) noexcept {
    using std::sqrt;
    const T& ri = io.radius_i;
    const T& rj = io.radius_j;
    const Vec3Of<T> d = io.position_i() - io.position_j();
    const T distance2 = norm2(d);
    const T reach = ri + rj;
    const auto touching = distance2 < reach * reach;
    const T distance = sqrt(distance2);
    // One division for 1/distance, R* = ri rj / reach and m* = mi mj / (mi + mj).
    // The masses from the radii (as Particles::massOf: no mass array to gather from).
    const T mi = m.density_i * sphereVolume(ri);
    const T mj = m.density_j * sphereVolume(rj);
    const T mass_sum = mi + mj;
    const T q = T(1.0) / (distance * reach * mass_sum);
    const Vec3Of<T> normal = d * (reach * mass_sum * q);
    const T r_eff = ri * rj * (distance * mass_sum * q);
    const T overlap = reach - distance; // < 0 where apart
    const T m_eff = mi * mj * (distance * reach * q);

    const Vec3Of<T> wi = io.spin_i();
    const Vec3Of<T> wj = io.spin_j();
    const Vec3Of<T> vi = io.velocity_i();
    const Vec3Of<T> vj = io.velocity_j();
    const BasicContactKinematics<T> k{
        normal, overlap, contactVelocity(vi, vj, wi, wj, ri, rj, normal), r_eff, m_eff};
    BasicTangentialHistory<T> h = io.history();
    const T contact_root = sqrt(r_eff * overlap); // NaN where apart, not selected
    const BasicContactForce<T> f = hertzMindlin(m.constants, k, contact_root, dt, h);

    const T zero(0.0);
    const Vec3Of<T> zero3{zero, zero, zero};
    io.storeHistory({select(touching, h.spring_force, zero3), select(touching, h.overlap, zero)});
    io.storeForce(select(touching, f.force, zero3));
    io.storeAxis(select(touching, cross(normal, f.tangential), zero3));
    if constexpr (kHeat) {
        // ConductanceGraph's contact radius a = sqrt(factor R* delta), from the square root
        // the force already took (the same to an ulp or two).
        io.storeConductance(
            select(touching,
                   m.coefficient * contactRadiusFromRoot(sqrt_radius_factor, contact_root), zero));
    }
}

} // namespace tdem::detail
