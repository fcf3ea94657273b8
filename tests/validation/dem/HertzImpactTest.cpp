// Issue 2, test 1: elastic head-on impacts against Hertz theory.

#include "ImpactHarness.hpp"

#include <gtest/gtest.h>

namespace tdem::test {
namespace {

constexpr double kRadius = 0.002;

struct Case {
    bool on_plane;
    double speed; ///< approach speed of the two bodies [m/s]
};

class HertzElasticImpact : public ::testing::TestWithParam<Case> {};

TEST_P(HertzElasticImpact, DurationOverlapAndForceWithinOnePercentOfHertz) {
    const Case c = GetParam();
    const Material m = glass(1.0, 0.0);
    const double e_star_pair = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
    const double mass = m.density * sphereVolume(kRadius);
    // Sphere-plane: the wall is a body of the same material, infinite radius and mass.
    const double r_eff = c.on_plane ? kRadius : 0.5 * kRadius;
    const double m_eff = c.on_plane ? mass : 0.5 * mass;
    const HertzImpact theory = hertzImpact(e_star_pair, r_eff, m_eff, c.speed);

    // dt = t_c / 400: velocity Verlet's error is second order, ~3e-6 here (1e-3 at 30 steps per
    // contact), so 1e-4 is a tight bound that still leaves room for round-off; the issue asks
    // for 1%.
    const double dt = theory.contact_time / 400.0;
    const Vec3 velocity = c.on_plane ? Vec3{0, 0, -c.speed} : Vec3{-0.5 * c.speed, 0, 0};
    const ImpactRecord r = runImpact(m, kRadius, c.on_plane, velocity, {}, 1e-7, dt);

    EXPECT_NEAR(r.contact_time / theory.contact_time, 1.0, 1e-4);
    EXPECT_NEAR(r.max_overlap / theory.max_overlap, 1.0, 1e-4);
    EXPECT_NEAR(r.max_force / theory.max_force, 1.0, 1e-4);
    // Elastic: the rebound speed equals the impact speed.
    const double rebound = c.on_plane ? r.velocity_after.z : 2.0 * r.velocity_after.x;
    EXPECT_NEAR(rebound / c.speed, 1.0, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(SpheresAndPlane, HertzElasticImpact,
                         ::testing::Values(Case{false, 0.1}, Case{false, 2.0}, Case{true, 0.1},
                                           Case{true, 2.0}),
                         [](const auto& test_info) {
                             return std::string(test_info.param.on_plane ? "Plane" : "Sphere") +
                                    (test_info.param.speed < 1.0 ? "Slow" : "Fast");
                         });

TEST(HertzElasticImpact, DefaultTimeStepStaysWithinTwoPerMille) {
    // At the production step dt = 0.2 t_R a 1 m/s sphere-sphere contact lasts ~29 steps; the
    // peak and the duration (touch and separation interpolated) are then within ~6e-4 of Hertz.
    const Material m = glass(1.0, 0.0);
    const double e_star = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
    const double mass = m.density * sphereVolume(kRadius);
    const HertzImpact theory = hertzImpact(e_star, 0.5 * kRadius, 0.5 * mass, 1.0);
    const double dt = 0.2 * rayleighTime(m, kRadius);
    const ImpactRecord r = runImpact(m, kRadius, false, {-0.5, 0, 0}, {}, 1e-7, dt);
    EXPECT_NEAR(r.contact_time / theory.contact_time, 1.0, 2e-3);
    EXPECT_NEAR(r.max_overlap / theory.max_overlap, 1.0, 2e-3);
}

} // namespace
} // namespace tdem::test
