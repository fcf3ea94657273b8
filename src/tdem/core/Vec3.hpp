#pragma once

#include <cmath>

namespace tdem {

/// A 3-vector of doubles in SI units. Plain aggregate so arrays of it stay contiguous.
struct Vec3 {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;

    constexpr Vec3& operator+=(const Vec3& o) noexcept {
        x += o.x;
        y += o.y;
        z += o.z;
        return *this;
    }
    constexpr Vec3& operator-=(const Vec3& o) noexcept {
        x -= o.x;
        y -= o.y;
        z -= o.z;
        return *this;
    }
    constexpr Vec3& operator*=(double s) noexcept {
        x *= s;
        y *= s;
        z *= s;
        return *this;
    }
    friend constexpr bool operator==(const Vec3&, const Vec3&) = default;
};

constexpr Vec3 operator+(Vec3 a, const Vec3& b) noexcept {
    return a += b;
}
constexpr Vec3 operator-(Vec3 a, const Vec3& b) noexcept {
    return a -= b;
}
constexpr Vec3 operator-(const Vec3& a) noexcept {
    return {-a.x, -a.y, -a.z};
}
constexpr Vec3 operator*(Vec3 a, double s) noexcept {
    return a *= s;
}
constexpr Vec3 operator*(double s, Vec3 a) noexcept {
    return a *= s;
}
constexpr Vec3 operator/(const Vec3& a, double s) noexcept {
    return {a.x / s, a.y / s, a.z / s};
}

constexpr double dot(const Vec3& a, const Vec3& b) noexcept {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
constexpr Vec3 cross(const Vec3& a, const Vec3& b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
constexpr double norm2(const Vec3& a) noexcept {
    return dot(a, a);
}
inline double norm(const Vec3& a) noexcept {
    return std::sqrt(norm2(a));
}
/// `condition ? a : b`, component by component: a select, not a branch, so that loops using it
/// vectorise.
constexpr Vec3 select(bool condition, const Vec3& a, const Vec3& b) noexcept {
    return {condition ? a.x : b.x, condition ? a.y : b.y, condition ? a.z : b.z};
}
inline bool isFinite(const Vec3& a) noexcept {
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

} // namespace tdem
