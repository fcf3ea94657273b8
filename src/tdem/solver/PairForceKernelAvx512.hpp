#pragma once

// The pair loop written out for AVX-512, eight entries per instruction: with one particle
// material (the pair's constants broadcast) or several (gathered from the material tables per
// entry). The formulas are not here: each group of eight entries runs pairEntry()
// (PairForceKernelEntry.hpp, with hertzMindlin) instantiated for eight lanes
// (core/SimdDoubles.hpp) through EightEntries, the source the plain loop of PairForceKernel.hpp
// runs for one entry through OneEntry.
//
// Why the gathers by hand: GCC vectorises the plain loop for one material, but it loads each
// component of the six gathered vectors (x, v, w of i and of j) with its own scalar load and
// insert, about half of the loop's instructions; for several materials it does not vectorise it
// at all (the per-entry lookup of the pair's constants). Here a sphere's vector is one masked
// 256-bit load and eight of them are transposed into three component vectors with seven shuffles.
//
// Bitwise the same as the plain loop: the lanes run the same operations on the same operands in
// the same order (the build never contracts a multiply and an add, see CMakeLists.txt).
// PairForceKernelTest checks it entry by entry.

#if defined(__AVX512F__) && defined(__AVX512VL__)

#define TDEM_PAIR_FORCE_AVX512 1

#include "tdem/contact/ContactParameters.hpp"
#include "tdem/contact/HertzMindlin.hpp"
#include "tdem/core/Simd.hpp"
#include "tdem/core/SimdDoubles.hpp"
#include "tdem/core/Vec3.hpp"
#include "tdem/solver/PairForceArrays.hpp"
#include "tdem/solver/PairForceKernelEntry.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <immintrin.h>

namespace tdem::detail {

static_assert(sizeof(Vec3) == 3 * sizeof(double));
static_assert(sizeof(TangentialHistory) == 4 * sizeof(double));

// The helpers below are always inlined: a call would pass their vectors through memory, and past
// a few uses GCC 12 stops inlining gatherVec3 on its own (an out-of-line copy was measurably
// slower: docs/performance.md, "What was tried").
//
// GCC 12's unmasked forms of a few intrinsics start from an "undefined" vector that it then
// warns of (-Wmaybe-uninitialized, GCC bug 105593); the masked forms with every lane kept
// compile to the same instructions and do not warn.
[[gnu::always_inline]] inline __m512d unpackLow(__m512d a, __m512d b) noexcept {
    return _mm512_maskz_unpacklo_pd(0xff, a, b);
}
[[gnu::always_inline]] inline __m512d unpackHigh(__m512d a, __m512d b) noexcept {
    return _mm512_maskz_unpackhi_pd(0xff, a, b);
}
/// a in the low half, b in the high half.
[[gnu::always_inline]] inline __m512d halves(__m256d a, __m256d b) noexcept {
    return _mm512_maskz_insertf64x4(0xff, _mm512_maskz_insertf64x4(0xff, _mm512_setzero_pd(), a, 0),
                                    b, 1);
}

/// base[index[0]] .. base[index[7]]. The mask keeps each load inside its 24-byte record, so the
/// last sphere's never reads past the array.
[[gnu::always_inline]] inline Lanes3<Doubles8>
gatherVec3(const Vec3* __restrict base, const std::uint32_t* __restrict index) noexcept {
    const auto record = [&](int k) { return _mm256_maskz_loadu_pd(0x7, &base[index[k]].x); };
    const auto pair = [&](int lo, int hi) { return halves(record(lo), record(hi)); };
    const __m512d r04 = pair(0, 4); // x0 y0 z0 0 | x4 y4 z4 0
    const __m512d r15 = pair(1, 5);
    const __m512d r26 = pair(2, 6);
    const __m512d r37 = pair(3, 7);
    const __m512d xz01 = unpackLow(r04, r15); // x0 x1 z0 z1 x4 x5 z4 z5
    const __m512d y01 = unpackHigh(r04, r15); // y0 y1 0 0 y4 y5 0 0
    const __m512d xz23 = unpackLow(r26, r37); // x2 x3 z2 z3 x6 x7 z6 z7
    const __m512d y23 = unpackHigh(r26, r37);
    const __m512i low = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
    const __m512i high = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
    return {Doubles8(_mm512_permutex2var_pd(xz01, low, xz23)),
            Doubles8(_mm512_permutex2var_pd(y01, low, y23)),
            Doubles8(_mm512_permutex2var_pd(xz01, high, xz23))};
}

/// Eight consecutive histories in lanes.
[[gnu::always_inline]] inline BasicTangentialHistory<Doubles8>
loadHistory(const TangentialHistory* __restrict h) noexcept {
    const double* p = &h->spring_force.x;
    const __m512d h01 = _mm512_loadu_pd(p); // sx0 sy0 sz0 d0 | sx1 sy1 sz1 d1
    const __m512d h23 = _mm512_loadu_pd(p + 8);
    const __m512d h45 = _mm512_loadu_pd(p + 16);
    const __m512d h67 = _mm512_loadu_pd(p + 24);
    const __m512d xz03 = unpackLow(h01, h23);  // sx0 sx2 sz0 sz2 sx1 sx3 sz1 sz3
    const __m512d yd03 = unpackHigh(h01, h23); // sy0 sy2 d0 d2 sy1 sy3 d1 d3
    const __m512d xz47 = unpackLow(h45, h67);
    const __m512d yd47 = unpackHigh(h45, h67);
    const __m512i low = _mm512_setr_epi64(0, 4, 1, 5, 8, 12, 9, 13);
    const __m512i high = _mm512_setr_epi64(2, 6, 3, 7, 10, 14, 11, 15);
    return {{Doubles8(_mm512_permutex2var_pd(xz03, low, xz47)),
             Doubles8(_mm512_permutex2var_pd(yd03, low, yd47)),
             Doubles8(_mm512_permutex2var_pd(xz03, high, xz47))},
            Doubles8(_mm512_permutex2var_pd(yd03, high, yd47))};
}

/// The inverse of loadHistory.
[[gnu::always_inline]] inline void
storeHistory(TangentialHistory* __restrict h, const BasicTangentialHistory<Doubles8>& v) noexcept {
    const __m512d spring_x = static_cast<__m512d>(v.spring_force.x);
    const __m512d spring_y = static_cast<__m512d>(v.spring_force.y);
    const __m512d spring_z = static_cast<__m512d>(v.spring_force.z);
    const __m512d overlap = static_cast<__m512d>(v.overlap);
    const __m512i first = _mm512_setr_epi64(0, 2, 8, 10, 1, 3, 9, 11);    // entries 0-3
    const __m512i second = _mm512_setr_epi64(4, 6, 12, 14, 5, 7, 13, 15); // entries 4-7
    const __m512d xz03 = _mm512_permutex2var_pd(spring_x, first, spring_z);
    const __m512d yd03 = _mm512_permutex2var_pd(spring_y, first, overlap);
    const __m512d xz47 = _mm512_permutex2var_pd(spring_x, second, spring_z);
    const __m512d yd47 = _mm512_permutex2var_pd(spring_y, second, overlap);
    double* p = &h->spring_force.x;
    _mm512_storeu_pd(p, unpackLow(xz03, yd03));
    _mm512_storeu_pd(p + 8, unpackHigh(xz03, yd03));
    _mm512_storeu_pd(p + 16, unpackLow(xz47, yd47));
    _mm512_storeu_pd(p + 24, unpackHigh(xz47, yd47));
}

/// What eight entries' material pairs make of them: the masses' densities, the contact
/// constants (ContactConstants) and the conductance coefficient.
/// The contact constants are ContactConstants' fields, so that hertzMindlin takes this struct.
struct PairLanes {
    Doubles8 density_i;
    Doubles8 density_j;
    Doubles8 normal_factor;
    Doubles8 shear_factor;
    Doubles8 damping_ratio;
    Doubles8 tangential_damping;
    Doubles8 friction;
    Doubles8 coefficient; ///< g; zero without heat
};

/// The lanes of one material pair, for every entry.
[[gnu::always_inline]] inline PairLanes broadcast(double density, const ContactConstants& c,
                                                  double coefficient) noexcept {
    return {Doubles8(density),        Doubles8(density),         Doubles8(c.normal_factor),
            Doubles8(c.shear_factor), Doubles8(c.damping_ratio), Doubles8(c.tangential_damping),
            Doubles8(c.friction),     Doubles8(coefficient)};
}

/// The lanes of entries i[0..7] - j[0..7] from the material tables, gathered (the tables are a
/// few hundred bytes and stay in L1).
template <bool kHeat>
[[gnu::always_inline]] inline PairLanes
gatherPairs(const PairForceArrays& a, const PairConductionArrays& heat, const ContactTable& table,
            const std::uint32_t* __restrict i, const std::uint32_t* __restrict j) noexcept {
    static_assert(sizeof(ContactConstants) == 5 * sizeof(double));
    const std::uint16_t* __restrict type = a.type;
    const auto types = [&](const std::uint32_t* index) {
        return _mm256_setr_epi32(type[index[0]], type[index[1]], type[index[2]], type[index[3]],
                                 type[index[4]], type[index[5]], type[index[6]], type[index[7]]);
    };
    const __m256i ti = types(i);
    const __m256i tj = types(j);
    const auto pair_of = [&](std::size_t width) {
        return _mm256_add_epi32(_mm256_mullo_epi32(ti, _mm256_set1_epi32(static_cast<int>(width))),
                                tj);
    };
    const __m256i fields =
        _mm256_mullo_epi32(pair_of(table.types()), _mm256_set1_epi32(5)); // 5 doubles a pair
    const double* constants = reinterpret_cast<const double*>(table.allConstants().data());
    const auto gather = [](__m256i index, const double* base) {
        return Doubles8(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xff, index, base, 8));
    };
    return {gather(ti, a.density),
            gather(tj, a.density),
            gather(fields, constants + 0),
            gather(fields, constants + 1),
            gather(fields, constants + 2),
            gather(fields, constants + 3),
            gather(fields, constants + 4),
            kHeat ? gather(pair_of(heat.materials), heat.coefficient) : Doubles8(0.0)};
}

/// pairEntry's access to eight entries of the AVX-512 loop: the spheres' values gathered and
/// transposed, the outputs stored as lanes.
struct EightEntries {
    const PairForceArrays& a;
    const std::uint32_t* __restrict i;       ///< the eight owners
    const std::uint32_t* __restrict j;       ///< the eight neighbours
    TangentialHistory* __restrict histories; ///< the eight entries'
    double* __restrict conductance;          ///< the eight entries' (with kHeat)
    std::size_t e;                           ///< the first one's in the chunk arrays
    Doubles8 radius_i;
    Doubles8 radius_j;

    Lanes3<Doubles8> position_i() const noexcept { return gatherVec3(a.position, i); }
    Lanes3<Doubles8> position_j() const noexcept { return gatherVec3(a.position, j); }
    Lanes3<Doubles8> velocity_i() const noexcept { return gatherVec3(a.velocity, i); }
    Lanes3<Doubles8> velocity_j() const noexcept { return gatherVec3(a.velocity, j); }
    Lanes3<Doubles8> spin_i() const noexcept { return gatherVec3(a.spin, i); }
    Lanes3<Doubles8> spin_j() const noexcept { return gatherVec3(a.spin, j); }
    BasicTangentialHistory<Doubles8> history() const noexcept { return loadHistory(histories); }
    void storeHistory(const BasicTangentialHistory<Doubles8>& h) const noexcept {
        detail::storeHistory(histories, h);
    }
    void storeForce(const Lanes3<Doubles8>& f) const noexcept { store(a.force, f); }
    void storeAxis(const Lanes3<Doubles8>& n) const noexcept { store(a.axis, n); }
    void storeConductance(const Doubles8& k) const noexcept { k.store_unaligned(conductance); }
    void store(const Vec3Columns& target, const Lanes3<Doubles8>& v) const noexcept {
        v.x.store_unaligned(target.x + e);
        v.y.store_unaligned(target.y + e);
        v.z.store_unaligned(target.z + e);
    }
};

// The library's square root of eight lanes is the unmasked intrinsic, of which GCC 12 warns as
// above (bug 105593); the warning points into the intrinsics header, and it is off only where
// this loop inlines it.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
/// Entries [begin, begin + count) of pairForceLoop<kOneMaterial, kHeat>, count a multiple of 8,
/// the same arrays and the same results.
template <bool kOneMaterial, bool kHeat>
void pairForceLoopAvx512(const PairForceArrays& a, const PairConductionArrays& heat,
                         const ContactTable& table, double dt, std::size_t begin,
                         std::size_t count) noexcept {
    const double sqrt_radius_factor = std::sqrt(heat.radius_factor);
    const PairLanes single =
        broadcast(a.density[0], table.constants(0, 0), kHeat ? heat.coefficient[0] : 0.0);
    const __m512d zero = _mm512_setzero_pd();
    const std::uint32_t* __restrict owner = a.owner;
    const std::uint32_t* __restrict neighbor = a.neighbor + begin;
    TangentialHistory* __restrict history = a.history + begin;
    for (std::size_t e = 0; e < count; e += 8) {
        const std::uint32_t* i = owner + e;
        const std::uint32_t* j = neighbor + e;
        const __m256i i_index = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(i));
        const __m256i j_index = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(j));
        // A gather's indices are signed: fine below 2^31 spheres per rank (600 GB of them).
        // (Masked, from zeros: the unmasked gather's start value is another of GCC 12's warnings.)
        EightEntries io{
            .a = a,
            .i = i,
            .j = j,
            .histories = history + e,
            .conductance = kHeat ? heat.conductance + e : nullptr,
            .e = e,
            .radius_i = Doubles8(_mm512_mask_i32gather_pd(zero, 0xff, i_index, a.radius, 8)),
            .radius_j = Doubles8(_mm512_mask_i32gather_pd(zero, 0xff, j_index, a.radius, 8))};
        PairLanes c = single;
        if constexpr (!kOneMaterial) {
            c = gatherPairs<kHeat>(a, heat, table, i, j);
        }
        pairEntry<kHeat>(
            io, PairEntryMaterials<Doubles8, PairLanes>{c.density_i, c.density_j, c, c.coefficient},
            sqrt_radius_factor, dt);
    }
}

#pragma GCC diagnostic pop

} // namespace tdem::detail

#endif
