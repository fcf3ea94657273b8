#pragma once

#include "tdem/contact/ContactParameters.hpp"
#include "tdem/core/Simd.hpp"
#include "tdem/core/Vec3.hpp"

#include <cmath>

namespace tdem {

/// What a contact remembers between steps: the tangential spring force and the overlap at the last
/// step (to scale the spring when the contact unloads). T is the number type (core/Simd.hpp):
/// double for one contact, a lane type for several.
template <class T>
struct BasicTangentialHistory {
    Vec3Of<T> spring_force; ///< [N], in the tangent plane
    T overlap = T(0.0);     ///< [m]
};
using TangentialHistory = BasicTangentialHistory<double>;

/// Hertz-Mindlin contact with the paper's damping (Kiani-Oshtorjani & Jalali 2019, Eqs. 22-33;
/// doi:10.1016/j.ijheatmasstransfer.2019.118753), as docs/models.md, "Forces and torques" states
/// it:
///
///   F_n = K_n d^(3/2) - eta_n v_n >= 0,     K_n = 4/3 E* sqrt(R*)
///   eta_n = alpha sqrt(m* K_n) d^(1/4)      (Eq. 28; equals 2 sqrt(5/6) |beta| sqrt(S_n m*))
///   dF_s = -K_t v_t dt,  F_t = F_s - eta_t v_t,  |F_t| <= mu F_n,   K_t = 8 G* sqrt(R* d)
///   eta_t = alpha sqrt(2/3 m* K_t)
///
/// d is the overlap, v_n and v_t the normal and tangential parts of the contact-point velocity of
/// i relative to j, F_s the tangential spring force (the history).
///
/// Choices (the paper leaves them open or is wrong; docs/models.md, "Choices and why"):
/// - The spring is incremental (Mindlin-Deresiewicz): the force grows by K_t times the slip
///   increment, and when the contact unloads (d falls) it is scaled by K_t(new)/K_t(old) =
///   sqrt(d_new/d_old), so it vanishes with the contact. Energy is never created (checked in
///   the oblique-impact tests). LIGGGHTS' F_t = -K_t(d) xi on the total displacement xi instead
///   creates ~1% of the impact energy in a sticking impact (measured with that form).
/// - eta_t is the Mindlin-consistent dashpot (the form of eta_n with the tangential stiffness
///   K_t in place of S_n = 3/2 K_n sqrt(d)), as LIGGGHTS and EDEM use; the paper's eta_t = eta_n
///   over-damps the tangential mode by sqrt(S_n/K_t) ~ 1.1.
/// - When sliding, the spring is reset so that spring plus dashpot equals the Coulomb limit (the
///   LIGGGHTS convention), so re-sticking starts from a consistent state.
///
/// A wall is the limit R_j, m_j -> infinity: pass R* = R_i, m* = m_i.
template <class T>
struct BasicContactKinematics {
    Vec3Of<T> normal;            ///< unit, from j towards i
    T overlap;                   ///< d > 0 [m]
    Vec3Of<T> relative_velocity; ///< of i relative to j at the contact point [m/s]
    T effective_radius;
    T effective_mass;
};
using ContactKinematics = BasicContactKinematics<double>;

template <class T>
struct BasicContactForce {
    Vec3Of<T> force;      ///< on i (j feels -force) [N]
    Vec3Of<T> tangential; ///< tangential part of force, for the torques [N]
    T normal_force;       ///< F_n >= 0 [N]
};
using ContactForce = BasicContactForce<double>;

/// Contact-point velocity of i relative to j: v_i - v_j - (R_i w_i + R_j w_j) x n, n from j to i.
template <class T>
[[gnu::always_inline]] inline Vec3Of<T>
contactVelocity(const Vec3Of<T>& v_i, const Vec3Of<T>& v_j, const Vec3Of<T>& w_i,
                const Vec3Of<T>& w_j, const T& r_i, const T& r_j, const Vec3Of<T>& n) noexcept {
    return v_i - v_j - cross(w_i * r_i + w_j * r_j, n);
}

/// Evaluates the contact and advances its history by dt, given the pair's constants and
/// `contact_root` = sqrt(R* d), d = k.overlap (NaN where d < 0; the result is then garbage to
/// be selected away). Both stiffnesses are that root times a constant (K_n sqrt(d) and K_t),
/// and the heat's contact radius is too, so one square root serves all three. Pure apart from
/// `history`. The result equals the formulas above to round-off.
///
/// `Constants` is ContactConstants, or a struct of the same fields in lanes of T (the vector
/// pair loop's, several material pairs at once). Written without branches (both sides of each
/// choice are computed, then one is selected) and only with core/Simd.hpp's operations, so that
/// the scalar pair loop, the wall contacts and the vector pair loop run this one source: T =
/// double, or eight lanes for eight contacts. The selected value is the one a branch would
/// compute, so the numbers are the same as a branching version's, bit for bit, in every lane.
template <class T, class Constants>
[[gnu::always_inline]] inline BasicContactForce<T>
hertzMindlin(const Constants& c, const BasicContactKinematics<T>& k, const T& contact_root,
             double dt, BasicTangentialHistory<T>& history) noexcept {
    using std::abs;
    using std::sqrt;
    const T zero(0.0);
    const Vec3Of<T>& n = k.normal;
    const T& d = k.overlap;
    const T kn_sqrt_d = c.normal_factor * contact_root; // K_n sqrt(d) = 2/3 S_n
    const T vn = dot(k.relative_velocity, n);
    const T damping_root = sqrt(k.effective_mass * kn_sqrt_d);
    const T fn_unclamped = kn_sqrt_d * d - c.damping_ratio * damping_root * vn;
    const T fn = select(zero < fn_unclamped, fn_unclamped, zero); // std::max(0, .)

    // Keep the spring in the current tangent plane with its length (rigid rotation of the
    // contact), scale it down by sqrt(d/d_old) if the contact unloads, then add this step's slip.
    const Vec3Of<T> old = history.spring_force;
    const T old_length2 = norm2(old);
    const Vec3Of<T> projected = old - n * dot(old, n);
    const T projected_length2 = norm2(projected);
    const auto unloading = d < history.overlap;
    const T numerator = select(unloading, old_length2 * d, old_length2);
    const T denominator = select(unloading, projected_length2 * history.overlap, projected_length2);
    const T scale2 = select(denominator > zero, numerator / denominator, zero);
    // The normal turns by ~|w| dt per step, so scale2 - 1 is ~1e-12 while loaded: there
    // sqrt(1 + x) = 1 + x/2 - x^2/8 + ..., and for |x| < 1e-8 the dropped term is < 2e-17,
    // below the rounding of the square root itself.
    const T x = scale2 - T(1.0);
    const T factor = select(abs(x) < T(1e-8), T(1.0) + T(0.5) * x, sqrt(scale2));
    Vec3Of<T> spring = select(old_length2 > zero, projected * factor, old);
    const Vec3Of<T> vt = k.relative_velocity - n * vn;
    const T kt = c.shear_factor * contact_root;
    spring -= vt * (kt * T(dt));

    const T eta_t = c.tangential_damping * damping_root;
    Vec3Of<T> ft = spring - vt * eta_t;
    const T ft_max = c.friction * fn;
    const T ft_length2 = norm2(ft);
    const auto sliding = ft_length2 > ft_max * ft_max;
    ft = select(sliding, ft * (ft_max / sqrt(ft_length2)), ft);
    spring = select(sliding, ft + vt * eta_t, spring);
    history.spring_force = spring;
    history.overlap = d;
    return {n * fn + ft, ft, fn};
}

/// Evaluates the contact and advances its history by dt. Pure apart from `history`.
inline ContactForce hertzMindlin(const ContactParameters& p, const ContactKinematics& k, double dt,
                                 TangentialHistory& history) noexcept {
    return hertzMindlin(ContactConstants(p), k, std::sqrt(k.effective_radius * k.overlap), dt,
                        history);
}

/// Elastic energy stored in a contact: 2/5 K_n d^(5/2) + |F_s|^2 / (2 K_t) [J]. For energy checks.
inline double contactElasticEnergy(const ContactParameters& p, double overlap,
                                   double effective_radius,
                                   const TangentialHistory& history) noexcept {
    const double kn = 4.0 / 3.0 * p.effective_modulus * std::sqrt(effective_radius);
    const double kt = 8.0 * p.effective_shear_modulus * std::sqrt(effective_radius * overlap);
    return 0.4 * kn * overlap * overlap * std::sqrt(overlap) +
           0.5 * norm2(history.spring_force) / kt;
}

} // namespace tdem
