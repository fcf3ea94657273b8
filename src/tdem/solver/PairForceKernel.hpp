#pragma once

// The DEM's innermost loop: Hertz-Mindlin on a range of neighbour-list entries.

#include "tdem/contact/ContactParameters.hpp"
#include "tdem/contact/HertzMindlin.hpp"
#include "tdem/core/Material.hpp"
#include "tdem/core/Vec3.hpp"
#include "tdem/solver/PairForceArrays.hpp"
#include "tdem/solver/PairForceKernelAvx512.hpp"
#include "tdem/solver/PairForceKernelEntry.hpp"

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
#pragma GCC ivdep
    for (std::size_t e = 0; e < count; ++e) {
        const std::uint32_t i = owner[e];
        const std::uint32_t j = neighbor[e];
        // Component by component: GCC vectorises the loop over these loads, not over copies of
        // whole Vec3s into the input struct.
        const auto load = [](const Vec3& r) { return Vec3{r.x, r.y, r.z}; };
        const PairEntryGeometry<double> geometry =
            pairGeometry<double>({load(x[i]), load(x[j]), radius[i], radius[j],
                                  kOneMaterial ? single_density : density[type[i]],
                                  kOneMaterial ? single_density : density[type[j]]});
        const double g = !kHeat || kOneMaterial ? single_coefficient
                                                : coefficient[type[i] * materials + type[j]];
        // Not const: GCC keeps a const aggregate built by a call in memory, and the loop then does
        // not vectorise.
        PairEntryOutput<double> out = pairEntry<kHeat>(
            geometry, {load(v[i]), load(v[j]), load(spin[i]), load(spin[j])}, radius[i], radius[j],
            kOneMaterial ? single : table.constants(type[i], type[j]), g, sqrt_radius_factor, dt,
            history[e]);
        // Field by field: GCC does not vectorise the loop over a copy of the whole struct.
        history[e].spring_force = out.history.spring_force;
        history[e].overlap = out.history.overlap;
        force_x[e] = out.force.x;
        force_y[e] = out.force.y;
        force_z[e] = out.force.z;
        axis_x[e] = out.axis.x;
        axis_y[e] = out.axis.y;
        axis_z[e] = out.axis.z;
        if constexpr (kHeat) {
            chunk_conductance[e] = out.conductance;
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
