#pragma once

// The 8-lane double type the vector pair loop instantiates the contact laws for: GCC's
// std::experimental::simd (Parallelism TS 2), which ships with the compiler. With AVX-512 its
// ABI for eight doubles is one zmm register and its masks are mask registers, so the laws
// compile to the instructions a hand-written version would use; the type converts explicitly
// to and from __m512d for the loop's hand-written gathers and transposes. This is the one file
// that names the library.

#include <experimental/simd>

namespace tdem {

namespace stdx = std::experimental;

/// Eight doubles, one per lane: the native ABI where eight fit one register (AVX-512).
using Doubles8 = stdx::simd<double, stdx::simd_abi::deduce_t<double, 8>>;
using Mask8 = Doubles8::mask_type;

static_assert(Doubles8::size() == 8);

} // namespace tdem
