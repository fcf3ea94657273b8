#pragma once

// What a contact law needs of its number type T so that one source serves both the scalar loop
// (T = double) and the vector loop (T = eight lanes, core/SimdDoubles.hpp): arithmetic
// operators, comparisons giving a mask (bool for double), sqrt and abs found by argument-dependent
// lookup (`using std::sqrt;` first), and select(mask, yes, no) in place of `?:`, which a lane type
// cannot overload (below for double, beside the lane type for lanes). A law written only with these
// compiles for both, and each operation stays the same IEEE operation on the same operands in the
// same order in both instantiations, so the lanes are bit for bit what the scalar code computes
// (docs/models.md fixes the formulas).

#include "tdem/core/Vec3.hpp"

#include <type_traits>

namespace tdem {

/// `condition ? yes : no`: a select, not a branch, so that loops using it vectorise.
constexpr double select(bool condition, double yes, double no) noexcept {
    return condition ? yes : no;
}

/// A Vec3 of lanes: the components of several vectors, one lane each. The operators are Vec3's,
/// component by component in the same order, so each lane rounds as a Vec3 would.
template <class T>
struct Lanes3 {
    T x;
    T y;
    T z;

    Lanes3& operator-=(const Lanes3& o) noexcept {
        x = x - o.x;
        y = y - o.y;
        z = z - o.z;
        return *this;
    }
};

template <class T>
[[gnu::always_inline]] inline Lanes3<T> operator+(const Lanes3<T>& a, const Lanes3<T>& b) noexcept {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
[[gnu::always_inline]] inline Lanes3<T> operator-(const Lanes3<T>& a, const Lanes3<T>& b) noexcept {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
[[gnu::always_inline]] inline Lanes3<T> operator*(const Lanes3<T>& a, const T& s) noexcept {
    return {a.x * s, a.y * s, a.z * s};
}
template <class T>
[[gnu::always_inline]] inline T dot(const Lanes3<T>& a, const Lanes3<T>& b) noexcept {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
[[gnu::always_inline]] inline Lanes3<T> cross(const Lanes3<T>& a, const Lanes3<T>& b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
[[gnu::always_inline]] inline T norm2(const Lanes3<T>& a) noexcept {
    return dot(a, a);
}
template <class Mask, class T>
[[gnu::always_inline]] inline Lanes3<T> select(const Mask& condition, const Lanes3<T>& yes,
                                               const Lanes3<T>& no) noexcept {
    return {select(condition, yes.x, no.x), select(condition, yes.y, no.y),
            select(condition, yes.z, no.z)};
}

/// The 3-vector of number type T: Vec3 itself for double, so that scalar callers pass their
/// Vec3s unchanged.
template <class T>
using Vec3Of = std::conditional_t<std::is_same_v<T, double>, Vec3, Lanes3<T>>;

} // namespace tdem
