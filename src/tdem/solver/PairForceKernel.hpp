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

/// pairEntry's access to one entry of the plain loop: its spheres' values one by one, and its
/// outputs. Component by component: GCC vectorises the loop over these loads and stores, not
/// over copies of whole structs.
struct OneEntry {
    const PairForceArrays& a;
    TangentialHistory* __restrict entry_history; ///< the entry's
    double* __restrict conductance;              ///< the entry's (with kHeat)
    std::size_t e;                               ///< in the chunk arrays
    std::uint32_t i;
    std::uint32_t j;
    double radius_i;
    double radius_j;

    static Vec3 load(const Vec3& r) noexcept { return Vec3{r.x, r.y, r.z}; }
    Vec3 position_i() const noexcept { return load(a.position[i]); }
    Vec3 position_j() const noexcept { return load(a.position[j]); }
    Vec3 velocity_i() const noexcept { return load(a.velocity[i]); }
    Vec3 velocity_j() const noexcept { return load(a.velocity[j]); }
    Vec3 spin_i() const noexcept { return load(a.spin[i]); }
    Vec3 spin_j() const noexcept { return load(a.spin[j]); }
    TangentialHistory history() const noexcept {
        return {load(entry_history->spring_force), entry_history->overlap};
    }
    void storeHistory(const TangentialHistory& h) const noexcept {
        entry_history->spring_force = h.spring_force;
        entry_history->overlap = h.overlap;
    }
    void storeForce(const Vec3& f) const noexcept {
        a.force.x[e] = f.x;
        a.force.y[e] = f.y;
        a.force.z[e] = f.z;
    }
    void storeAxis(const Vec3& n) const noexcept {
        a.axis.x[e] = n.x;
        a.axis.y[e] = n.y;
        a.axis.z[e] = n.z;
    }
    void storeConductance(double k) const noexcept { *conductance = k; }
};

/// The loop of pairForces(). `kOneMaterial`: every particle has material 0, so the pair's
/// constants are loop-invariant (a per-entry lookup of a struct keeps GCC from vectorising).
/// `kHeat`: also each entry's conductance.
template <bool kOneMaterial, bool kHeat>
void pairForceLoop(const PairForceArrays& a, const PairConductionArrays& heat,
                   const ContactTable& table, double dt, std::size_t begin,
                   std::size_t count) noexcept {
    const double* __restrict radius = a.radius;
    const double* __restrict density = a.density;
    const std::uint16_t* __restrict type = a.type;
    const std::uint32_t* __restrict owner = a.owner;
    const std::uint32_t* __restrict neighbor = a.neighbor + begin;
    TangentialHistory* __restrict history = a.history + begin;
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
        OneEntry io{.a = a,
                    .entry_history = history + e,
                    .conductance = kHeat ? chunk_conductance + e : nullptr,
                    .e = e,
                    .i = i,
                    .j = j,
                    .radius_i = radius[i],
                    .radius_j = radius[j]};
        const double density_i = kOneMaterial ? density[0] : density[type[i]];
        const double density_j = kOneMaterial ? density[0] : density[type[j]];
        const double g = !kHeat || kOneMaterial ? single_coefficient
                                                : coefficient[type[i] * materials + type[j]];
        const ContactConstants pair = kOneMaterial ? single : table.constants(type[i], type[j]);
        pairEntry<kHeat>(
            io, PairEntryMaterials<double, ContactConstants>{density_i, density_j, pair, g},
            sqrt_radius_factor, dt);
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
