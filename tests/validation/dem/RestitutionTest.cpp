// Issue 2, test 2: with the paper's damping the restitution does not depend on the impact speed
// and matches an independent integration of the same contact law.

#include "ImpactHarness.hpp"

#include <gtest/gtest.h>
#include <numbers>

namespace tdem::test {
namespace {

constexpr double kRestitutionRadius = 0.002;

/// The normal contact law written out again from docs/models.md, "Forces and torques" (not from
/// the engine):
/// m* d'' = -max(0, K d^(3/2) + alpha sqrt(m* K) d^(1/4) d'), d(0) = 0, d'(0) = v, integrated by
/// RK4 with 200 000 steps per contact time until the bodies separate. Returns -d'(end) / v.
double referenceRestitution(double e_input, double e_star, double r_eff, double m_eff, double v) {
    const double log_e = std::log(e_input);
    const double alpha =
        -std::sqrt(5.0) * log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
    const double k = 4.0 / 3.0 * e_star * std::sqrt(r_eff);
    auto acceleration = [&](double d, double rate) {
        if (d <= 0.0) {
            return 0.0;
        }
        const double f =
            k * std::pow(d, 1.5) + alpha * std::sqrt(m_eff * k) * std::pow(d, 0.25) * rate;
        return -std::max(0.0, f) / m_eff;
    };
    const double t_c = hertzImpact(e_star, r_eff, m_eff, v).contact_time;
    const double h = t_c / 200000.0;
    double d = 0.0;
    double rate = v;
    for (;;) {
        const double k1d = rate, k1v = acceleration(d, rate);
        const double k2d = rate + 0.5 * h * k1v, k2v = acceleration(d + 0.5 * h * k1d, k2d);
        const double k3d = rate + 0.5 * h * k2v, k3v = acceleration(d + 0.5 * h * k2d, k3d);
        const double k4d = rate + h * k3v, k4v = acceleration(d + h * k3d, k4d);
        d += h / 6.0 * (k1d + 2.0 * k2d + 2.0 * k3d + k4d);
        rate += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        if (d < 0.0) {
            return -rate / v;
        }
    }
}

class DampedImpact : public ::testing::TestWithParam<bool> {};

TEST_P(DampedImpact, RestitutionIsSpeedIndependentAndMatchesReference) {
    const bool on_plane = GetParam();
    const Material m = glass(0.865, 0.0); // the paper's Table 1
    const double e_star = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
    const double mass = m.density * sphereVolume(kRestitutionRadius);
    const double r_eff = on_plane ? kRestitutionRadius : 0.5 * kRestitutionRadius;
    const double m_eff = on_plane ? mass : 0.5 * mass;

    // Hertz with d^(1/4) damping is self-similar in the impact speed: the reference restitution is
    // the same for every speed (checked at two), a property of the law, not of the engine.
    const double reference = referenceRestitution(0.865, e_star, r_eff, m_eff, 1.0);
    EXPECT_NEAR(referenceRestitution(0.865, e_star, r_eff, m_eff, 0.05), reference, 1e-6);

    for (const double speed : {0.05, 0.5, 3.0}) {
        const double t_c = hertzImpact(e_star, r_eff, m_eff, speed).contact_time;
        const Vec3 velocity = on_plane ? Vec3{0, 0, -speed} : Vec3{-0.5 * speed, 0, 0};
        const ImpactRecord r =
            runImpact(m, kRestitutionRadius, on_plane, velocity, {}, 1e-7, t_c / 400.0);
        const double rebound = on_plane ? r.velocity_after.z : 2.0 * r.velocity_after.x;
        // The d^(1/4) dashpot is not smooth at first touch, so the step error is first order here:
        // measured 2e-5 to 8e-5 from 1600 down to 100 steps per contact; 400 are used.
        EXPECT_NEAR(rebound / speed, reference, 1.5e-4) << "speed " << speed;
    }
    // The calibration alpha(e) is that of the linear dashpot carried over to Hertz (as in
    // LIGGGHTS/EDEM); it gives a real restitution close to, but not exactly, the input e.
    EXPECT_NEAR(reference, 0.865, 0.02) << "reference restitution " << reference;
}

INSTANTIATE_TEST_SUITE_P(SpheresAndPlane, DampedImpact, ::testing::Values(false, true),
                         [](const auto& test_info) {
                             return std::string(test_info.param ? "Plane" : "Sphere");
                         });

} // namespace
} // namespace tdem::test
