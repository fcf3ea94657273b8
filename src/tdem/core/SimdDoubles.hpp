#pragma once

// The 8-lane double type the vector pair loop instantiates the contact laws for: xsimd's batch
// of eight doubles for AVX-512 (Debian's libxsimd-dev), one zmm register whose comparisons give
// mask registers; each operator is one intrinsic, so the laws compile to the instructions a
// hand-written version would use. It converts to and from __m512d for the loop's hand-written
// gathers and transposes. This is the one file that names the library. On a build without
// AVX-512 it defines nothing (and not TDEM_SIMD_DOUBLES8): the laws then run as double only.

#if defined(__AVX512F__) && defined(__AVX512VL__)

#define TDEM_SIMD_DOUBLES8 1

#include <xsimd/xsimd.hpp>

namespace tdem {

/// Eight doubles, one per lane.
using Doubles8 = xsimd::batch<double, xsimd::avx512f>;
using Mask8 = Doubles8::batch_bool_type;

static_assert(Doubles8::size == 8);

/// `condition ? yes : no` lane by lane (core/Simd.hpp's select for the lane type).
[[gnu::always_inline]] inline Doubles8 select(const Mask8& condition, const Doubles8& yes,
                                              const Doubles8& no) noexcept {
    return xsimd::select(condition, yes, no);
}

} // namespace tdem

#endif
