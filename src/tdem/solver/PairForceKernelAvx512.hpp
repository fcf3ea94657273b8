#pragma once

// The pair loop written out in AVX-512, eight entries per instruction: with one particle material
// (the pair's constants broadcast) or several (gathered from the material tables per entry).
//
// Why by hand: GCC vectorises the loop of PairForceKernel.hpp for one material, but it loads each
// component of the six gathered vectors (x, v, w of i and of j) with its own scalar load and
// insert, about half of the loop's instructions; for several materials it does not vectorise it
// at all (the per-entry lookup of the pair's constants). Here a sphere's vector is one masked
// 256-bit load and eight of them are transposed into three component vectors with seven shuffles.
//
// Bitwise the same as the loop of PairForceKernel.hpp: every product, sum, quotient and square
// root is the same IEEE operation on the same operands in the same order (the build never
// contracts a multiply and an add, see CMakeLists.txt), and every `?:` is a blend on the same
// comparison. PairForceKernelTest checks it entry by entry.

#if defined(__AVX512F__) && defined(__AVX512VL__)

#define TDEM_PAIR_FORCE_AVX512 1

#include "tdem/contact/ContactParameters.hpp"
#include "tdem/contact/HertzMindlin.hpp"
#include "tdem/core/Material.hpp"
#include "tdem/core/Vec3.hpp"
#include "tdem/solver/PairForceArrays.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <immintrin.h>
#include <numbers>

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
[[gnu::always_inline]] inline __m512d squareRoot(__m512d a) noexcept {
    return _mm512_maskz_sqrt_pd(0xff, a);
}
/// a in the low half, b in the high half.
[[gnu::always_inline]] inline __m512d halves(__m256d a, __m256d b) noexcept {
    return _mm512_maskz_insertf64x4(0xff, _mm512_maskz_insertf64x4(0xff, _mm512_setzero_pd(), a, 0),
                                    b, 1);
}

/// Eight vectors as three vectors of components.
struct Lanes3 {
    __m512d x;
    __m512d y;
    __m512d z;
};

/// base[index[0]] .. base[index[7]]. The mask keeps each load inside its 24-byte record, so the
/// last sphere's never reads past the array.
[[gnu::always_inline]] inline Lanes3 gatherVec3(const Vec3* __restrict base,
                                                const std::uint32_t* __restrict index) noexcept {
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
    return {_mm512_permutex2var_pd(xz01, low, xz23), _mm512_permutex2var_pd(y01, low, y23),
            _mm512_permutex2var_pd(xz01, high, xz23)};
}

/// Eight consecutive histories as spring x, y, z and overlap.
struct HistoryLanes {
    Lanes3 spring;
    __m512d overlap;
};

[[gnu::always_inline]] inline HistoryLanes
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
    return {{_mm512_permutex2var_pd(xz03, low, xz47), _mm512_permutex2var_pd(yd03, low, yd47),
             _mm512_permutex2var_pd(xz03, high, xz47)},
            _mm512_permutex2var_pd(yd03, high, yd47)};
}

/// The inverse of loadHistory.
[[gnu::always_inline]] inline void storeHistory(TangentialHistory* __restrict h,
                                                const HistoryLanes& v) noexcept {
    const __m512i first = _mm512_setr_epi64(0, 2, 8, 10, 1, 3, 9, 11);    // entries 0-3
    const __m512i second = _mm512_setr_epi64(4, 6, 12, 14, 5, 7, 13, 15); // entries 4-7
    const __m512d xz03 = _mm512_permutex2var_pd(v.spring.x, first, v.spring.z);
    const __m512d yd03 = _mm512_permutex2var_pd(v.spring.y, first, v.overlap);
    const __m512d xz47 = _mm512_permutex2var_pd(v.spring.x, second, v.spring.z);
    const __m512d yd47 = _mm512_permutex2var_pd(v.spring.y, second, v.overlap);
    double* p = &h->spring_force.x;
    _mm512_storeu_pd(p, unpackLow(xz03, yd03));
    _mm512_storeu_pd(p + 8, unpackHigh(xz03, yd03));
    _mm512_storeu_pd(p + 16, unpackLow(xz47, yd47));
    _mm512_storeu_pd(p + 24, unpackHigh(xz47, yd47));
}

/// What eight entries' material pairs make of them: the masses' densities, the contact
/// constants (ContactConstants) and the conductance coefficient.
struct PairLanes {
    __m512d density_i;
    __m512d density_j;
    __m512d normal_factor;
    __m512d shear_factor;
    __m512d damping_ratio;
    __m512d tangential_damping;
    __m512d friction;
    __m512d coefficient; ///< g; zero without heat
};

/// The lanes of one material pair, for every entry.
[[gnu::always_inline]] inline PairLanes broadcast(double density, const ContactConstants& c,
                                                  double coefficient) noexcept {
    return {_mm512_set1_pd(density),         _mm512_set1_pd(density),
            _mm512_set1_pd(c.normal_factor), _mm512_set1_pd(c.shear_factor),
            _mm512_set1_pd(c.damping_ratio), _mm512_set1_pd(c.tangential_damping),
            _mm512_set1_pd(c.friction),      _mm512_set1_pd(coefficient)};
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
        return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xff, index, base, 8);
    };
    return {gather(ti, a.density),
            gather(tj, a.density),
            gather(fields, constants + 0),
            gather(fields, constants + 1),
            gather(fields, constants + 2),
            gather(fields, constants + 3),
            gather(fields, constants + 4),
            kHeat ? gather(pair_of(heat.materials), heat.coefficient) : _mm512_setzero_pd()};
}

/// Entries [begin, begin + count) of pairForceLoop<kOneMaterial, kHeat>, count a multiple of 8,
/// the same arrays and the same results.
template <bool kOneMaterial, bool kHeat>
void pairForceLoopAvx512(const PairForceArrays& a, const PairConductionArrays& heat,
                         const ContactTable& table, double dt, std::size_t begin,
                         std::size_t count) noexcept {
    const auto mul = [](__m512d p, __m512d q) { return _mm512_mul_pd(p, q); };
    const auto add = [](__m512d p, __m512d q) { return _mm512_add_pd(p, q); };
    const auto sub = [](__m512d p, __m512d q) { return _mm512_sub_pd(p, q); };
    const auto dot = [&](const Lanes3& p, const Lanes3& q) {
        return add(add(mul(p.x, q.x), mul(p.y, q.y)), mul(p.z, q.z));
    };
    const auto cross = [&](const Lanes3& p, const Lanes3& q) {
        return Lanes3{sub(mul(p.y, q.z), mul(p.z, q.y)), sub(mul(p.z, q.x), mul(p.x, q.z)),
                      sub(mul(p.x, q.y), mul(p.y, q.x))};
    };
    const auto scaled = [&](const Lanes3& p, __m512d s) {
        return Lanes3{mul(p.x, s), mul(p.y, s), mul(p.z, s)};
    };
    const auto minus = [&](const Lanes3& p, const Lanes3& q) {
        return Lanes3{sub(p.x, q.x), sub(p.y, q.y), sub(p.z, q.z)};
    };
    // `condition ? yes : no` lane by lane.
    const auto choose = [](__mmask8 condition, __m512d yes, __m512d no) {
        return _mm512_mask_blend_pd(condition, no, yes);
    };
    const auto choose3 = [&](__mmask8 condition, const Lanes3& yes, const Lanes3& no) {
        return Lanes3{choose(condition, yes.x, no.x), choose(condition, yes.y, no.y),
                      choose(condition, yes.z, no.z)};
    };
    const auto less = [](__m512d p, __m512d q) { return _mm512_cmp_pd_mask(p, q, _CMP_LT_OQ); };

    const __m512d zero = _mm512_setzero_pd();
    const __m512d one = _mm512_set1_pd(1.0);
    const __m512d half = _mm512_set1_pd(0.5);
    const __m512d small = _mm512_set1_pd(1e-8);
    const __m512d volume = _mm512_set1_pd(4.0 / 3.0 * std::numbers::pi);
    const __m512d step = _mm512_set1_pd(dt);
    const __m512d sqrt_radius_factor = _mm512_set1_pd(std::sqrt(heat.radius_factor));
    const PairLanes single =
        broadcast(a.density[0], table.constants(0, 0), kHeat ? heat.coefficient[0] : 0.0);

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
        const __m512d ri = _mm512_mask_i32gather_pd(zero, 0xff, i_index, a.radius, 8);
        const __m512d rj = _mm512_mask_i32gather_pd(zero, 0xff, j_index, a.radius, 8);
        PairLanes c = single;
        if constexpr (!kOneMaterial) {
            c = gatherPairs<kHeat>(a, heat, table, i, j);
        }

        const Lanes3 d = minus(gatherVec3(a.position, i), gatherVec3(a.position, j));
        const __m512d distance2 = dot(d, d);
        const __m512d reach = add(ri, rj);
        const __mmask8 touching = less(distance2, mul(reach, reach));
        const __m512d distance = squareRoot(distance2);
        const __m512d mi = mul(c.density_i, mul(mul(mul(volume, ri), ri), ri));
        const __m512d mj = mul(c.density_j, mul(mul(mul(volume, rj), rj), rj));
        const __m512d mass_sum = add(mi, mj);
        const __m512d distance_reach = mul(distance, reach);
        const __m512d q = _mm512_div_pd(one, mul(distance_reach, mass_sum));
        const Lanes3 n = scaled(d, mul(mul(reach, mass_sum), q));
        const __m512d r_eff = mul(mul(ri, rj), mul(mul(distance, mass_sum), q));
        const __m512d overlap = sub(reach, distance);
        const __m512d m_eff = mul(mul(mi, mj), mul(distance_reach, q));

        // contactVelocity: v_i - v_j - (w_i R_i + w_j R_j) x n.
        const Lanes3 wi = gatherVec3(a.spin, i);
        const Lanes3 wj = gatherVec3(a.spin, j);
        const Lanes3 lever{add(mul(wi.x, ri), mul(wj.x, rj)), add(mul(wi.y, ri), mul(wj.y, rj)),
                           add(mul(wi.z, ri), mul(wj.z, rj))};
        const Lanes3 rv =
            minus(minus(gatherVec3(a.velocity, i), gatherVec3(a.velocity, j)), cross(lever, n));

        // hertzMindlin.
        const HistoryLanes h = loadHistory(history + e);
        const __m512d contact_root = squareRoot(mul(r_eff, overlap));
        const __m512d kn_sqrt_d = mul(c.normal_factor, contact_root);
        const __m512d vn = dot(rv, n);
        const __m512d damping_root = squareRoot(mul(m_eff, kn_sqrt_d));
        const __m512d fn_elastic_damped =
            sub(mul(kn_sqrt_d, overlap), mul(mul(c.damping_ratio, damping_root), vn));
        const __m512d fn = choose(less(zero, fn_elastic_damped), fn_elastic_damped, zero);

        const Lanes3& old = h.spring;
        const __m512d old_length2 = dot(old, old);
        const Lanes3 projected = minus(old, scaled(n, dot(old, n)));
        const __m512d projected_length2 = dot(projected, projected);
        const __mmask8 unloading = less(overlap, h.overlap);
        const __m512d numerator = choose(unloading, mul(old_length2, overlap), old_length2);
        const __m512d denominator =
            choose(unloading, mul(projected_length2, h.overlap), projected_length2);
        const __m512d scale2 =
            choose(less(zero, denominator), _mm512_div_pd(numerator, denominator), zero);
        const __m512d x = sub(scale2, one);
        const __m512d factor =
            choose(less(_mm512_abs_pd(x), small), add(one, mul(half, x)), squareRoot(scale2));
        Lanes3 spring = choose3(less(zero, old_length2), scaled(projected, factor), old);
        const Lanes3 vt = minus(rv, scaled(n, vn));
        const __m512d kt = mul(c.shear_factor, contact_root);
        spring = minus(spring, scaled(vt, mul(kt, step)));

        const __m512d eta_t = mul(c.tangential_damping, damping_root);
        Lanes3 ft = minus(spring, scaled(vt, eta_t));
        const __m512d ft_max = mul(c.friction, fn);
        const __m512d ft_length2 = dot(ft, ft);
        const __mmask8 sliding = less(mul(ft_max, ft_max), ft_length2);
        ft = choose3(sliding, scaled(ft, _mm512_div_pd(ft_max, squareRoot(ft_length2))), ft);
        const Lanes3 vt_eta = scaled(vt, eta_t);
        spring = choose3(
            sliding, Lanes3{add(ft.x, vt_eta.x), add(ft.y, vt_eta.y), add(ft.z, vt_eta.z)}, spring);

        // Zeros and a cleared history where the spheres are apart.
        const auto kept = [&](__m512d v) { return _mm512_maskz_mov_pd(touching, v); };
        storeHistory(history + e,
                     {{kept(spring.x), kept(spring.y), kept(spring.z)}, kept(overlap)});
        const Lanes3 fn_n = scaled(n, fn);
        _mm512_storeu_pd(a.force.x + e, kept(add(fn_n.x, ft.x)));
        _mm512_storeu_pd(a.force.y + e, kept(add(fn_n.y, ft.y)));
        _mm512_storeu_pd(a.force.z + e, kept(add(fn_n.z, ft.z)));
        const Lanes3 axis = cross(n, ft);
        _mm512_storeu_pd(a.axis.x + e, kept(axis.x));
        _mm512_storeu_pd(a.axis.y + e, kept(axis.y));
        _mm512_storeu_pd(a.axis.z + e, kept(axis.z));
        if constexpr (kHeat) {
            _mm512_storeu_pd(heat.conductance + e,
                             kept(mul(c.coefficient, mul(sqrt_radius_factor, contact_root))));
        }
    }
}

} // namespace tdem::detail

#endif
