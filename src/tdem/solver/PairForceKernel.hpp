#pragma once

// The DEM's innermost loop: Hertz-Mindlin on a range of neighbour-list entries.

#include "tdem/contact/ContactParameters.hpp"
#include "tdem/contact/HertzMindlin.hpp"
#include "tdem/core/Material.hpp"
#include "tdem/core/Vec3.hpp"
#include "tdem/solver/PairForceArrays.hpp"
#include "tdem/solver/PairForceKernelAvx512.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace tdem {

namespace detail {

/// The loop of pairForces(). `kOneMaterial`: every particle has material 0, so the pair's
/// constants are loop-invariant (a per-entry lookup of a struct keeps GCC from vectorising).
/// `kHeat`: also each entry's conductance.
template <bool kOneMaterial, bool kHeat>
void pairForceLoop(const PairForceArrays& a, const PairConductionArrays& heat,
                   const ContactTable& table, double dt, std::size_t begin,
                   std::size_t count) noexcept {
    const Vec3* __restrict x = a.position;
    const Vec3* __restrict v = a.velocity;
    const Vec3* __restrict spin = a.spin;
    const double* __restrict radius = a.radius;
    const double* __restrict density = a.density;
    const double single_density = density[0];
    const std::uint16_t* __restrict type = a.type;
    const std::uint32_t* __restrict owner = a.owner;
    const std::uint32_t* __restrict neighbor = a.neighbor + begin;
    TangentialHistory* __restrict history = a.history + begin;
    double* __restrict force_x = a.force.x;
    double* __restrict force_y = a.force.y;
    double* __restrict force_z = a.force.z;
    double* __restrict axis_x = a.axis.x;
    double* __restrict axis_y = a.axis.y;
    double* __restrict axis_z = a.axis.z;
    double* __restrict chunk_conductance = heat.conductance;
    const double* __restrict coefficient = heat.coefficient;
    const std::size_t materials = heat.materials;
    const double sqrt_radius_factor = std::sqrt(heat.radius_factor);
    const double single_coefficient = kHeat ? coefficient[0] : 0.0;
    const ContactConstants single = table.constants(0, 0);
    const Vec3 zero{};
#pragma GCC ivdep
    for (std::size_t e = 0; e < count; ++e) {
        const std::uint32_t i = owner[e];
        const std::uint32_t j = neighbor[e];
        const Vec3 d = x[i] - x[j];
        const double distance2 = norm2(d);
        const double ri = radius[i];
        const double rj = radius[j];
        const double reach = ri + rj;
        const bool touching = distance2 < reach * reach;
        const double distance = std::sqrt(distance2);
        // One division for 1/distance, R* = ri rj / reach and m* = mi mj / (mi + mj).
        // The masses from the radii (as Particles::massOf: no mass array to gather from).
        const double mi = (kOneMaterial ? single_density : density[type[i]]) * sphereVolume(ri);
        const double mj = (kOneMaterial ? single_density : density[type[j]]) * sphereVolume(rj);
        const double mass_sum = mi + mj;
        const double q = 1.0 / (distance * reach * mass_sum);
        const Vec3 normal = d * (reach * mass_sum * q);
        const double r_eff = ri * rj * (distance * mass_sum * q);
        const ContactKinematics k{normal, reach - distance,
                                  contactVelocity(v[i], v[j], spin[i], spin[j], ri, rj, normal),
                                  r_eff, mi * mj * (distance * reach * q)};
        TangentialHistory h = history[e];
        const double contact_root = std::sqrt(r_eff * k.overlap); // NaN where apart
        const ContactForce c = hertzMindlin(
            kOneMaterial ? single : table.constants(type[i], type[j]), k, contact_root, dt, h);
        history[e].spring_force = select(touching, h.spring_force, zero);
        history[e].overlap = touching ? h.overlap : 0.0;
        const Vec3 f = select(touching, c.force, zero);
        const Vec3 axis = select(touching, cross(normal, c.tangential), zero);
        force_x[e] = f.x;
        force_y[e] = f.y;
        force_z[e] = f.z;
        axis_x[e] = axis.x;
        axis_y[e] = axis.y;
        axis_z[e] = axis.z;
        if constexpr (kHeat) {
            // ConductanceGraph's contact radius a = sqrt(factor R* delta), from the square root
            // the force already took (the same to an ulp or two; NaN where apart, not selected).
            const double g =
                kOneMaterial ? single_coefficient : coefficient[type[i] * materials + type[j]];
            const double contact_radius = sqrt_radius_factor * contact_root;
            chunk_conductance[e] = touching ? g * contact_radius : 0.0;
        }
    }
}

/// The chunk arrays moved on by `offset` entries (the list arrays are indexed by `begin`
/// instead): for the written-out loop's tail.
inline PairForceArrays fromEntry(const PairForceArrays& a, std::size_t offset) noexcept {
    PairForceArrays b = a;
    b.owner += offset;
    b.force = {a.force.x + offset, a.force.y + offset, a.force.z + offset};
    b.axis = {a.axis.x + offset, a.axis.y + offset, a.axis.z + offset};
    return b;
}

/// pairForceLoop<kOneMaterial, kHeat>, in AVX-512 where the build has it: eight entries at a
/// time, the last count % 8 through the loop above.
template <bool kOneMaterial, bool kHeat>
void pairForceLoopWrittenOut(const PairForceArrays& a, const PairConductionArrays& heat,
                             const ContactTable& table, double dt, std::size_t begin,
                             std::size_t count) noexcept {
#ifdef TDEM_PAIR_FORCE_AVX512
    const std::size_t written_out = count / 8 * 8;
    pairForceLoopAvx512<kOneMaterial, kHeat>(a, heat, table, dt, begin, written_out);
    if (written_out == count) {
        return;
    }
    PairConductionArrays tail_heat = heat;
    if constexpr (kHeat) {
        tail_heat.conductance += written_out;
    }
    pairForceLoop<kOneMaterial, kHeat>(fromEntry(a, written_out), tail_heat, table, dt,
                                       begin + written_out, count - written_out);
#else
    pairForceLoop<kOneMaterial, kHeat>(a, heat, table, dt, begin, count);
#endif
}

} // namespace detail

/// Entries [begin, begin + count), a chunk of a few dozen: evaluates each pair, advances its
/// history, and writes its force and torque axis into the chunk arrays (zeros and a cleared
/// history when the spheres are apart). Every entry is written from its own pair only. The loop
/// is flat over entries and branch-free (hertzMindlin selects rather than branches): on a build
/// with AVX-512 it runs eight entries per instruction (PairForceKernelAvx512.hpp), the same
/// numbers as a scalar loop. `one_material`: all particles are of material 0. `heat`:
/// with a conductance array, also each entry's conductance.
inline void pairForces(const PairForceArrays& a, const PairConductionArrays& heat,
                       const ContactTable& table, double dt, std::size_t begin, std::size_t count,
                       bool one_material) noexcept {
    const bool with_heat = heat.conductance != nullptr;
    if (one_material) {
        with_heat ? detail::pairForceLoopWrittenOut<true, true>(a, heat, table, dt, begin, count)
                  : detail::pairForceLoopWrittenOut<true, false>(a, heat, table, dt, begin, count);
    } else {
        with_heat ? detail::pairForceLoopWrittenOut<false, true>(a, heat, table, dt, begin, count)
                  : detail::pairForceLoopWrittenOut<false, false>(a, heat, table, dt, begin, count);
    }
}

} // namespace tdem
