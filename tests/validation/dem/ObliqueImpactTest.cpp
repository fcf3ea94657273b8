// Issue 2, test 3: oblique impacts of a sphere on a plane with friction.

#include "ImpactHarness.hpp"

#include <gtest/gtest.h>

namespace tdem::test {
namespace {

constexpr double kObliqueRadius = 0.002;

double stepFor(const Material& m, double normal_speed) {
    const double e_star = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
    const double mass = m.density * sphereVolume(kObliqueRadius);
    return hertzImpact(e_star, kObliqueRadius, mass, normal_speed).contact_time / 400.0;
}

TEST(ObliqueImpact, GrossSlidingMatchesTheImpulseSolution) {
    // Elastic normal (e = 1), mu = 0.3, tangential speed six times the normal one: the contact
    // slides throughout (the slip changes by 7/2 mu (1+e) v_n = 2.1 v_n < 6 v_n), so the
    // tangential impulse is mu times the normal one, J_n = 2 m v_n. Then
    //   v_t' = v_t - 2 mu v_n,   w' = R J_t / I = 5 mu v_n / R   (Maw, Barber & Fawcett 1976).
    const double mu = 0.3;
    const Material m = glass(1.0, mu);
    const double vn = 0.5;
    const double vt = 3.0;
    const ImpactRecord r =
        runImpact(m, kObliqueRadius, true, {vt, 0, -vn}, {}, 1e-7, stepFor(m, vn));
    // Measured 1e-8 relative; the first few steps, before the spring reaches the Coulomb limit,
    // carry a tangential impulse deficit of order (K_t dt)/(m) << 1e-5.
    EXPECT_NEAR(r.velocity_after.x / (vt - 2.0 * mu * vn), 1.0, 1e-5);
    EXPECT_NEAR(r.angular_velocity_after.y / (5.0 * mu * vn / kObliqueRadius), 1.0, 1e-5);
    EXPECT_NEAR(r.velocity_after.z / vn, 1.0, 1e-5);
    EXPECT_NEAR(r.velocity_after.y, 0.0, 1e-12);
}

TEST(ObliqueImpact, SlidingWithSpinOnlyChangesTheSpinAxisComponent) {
    // Same as above but the sphere arrives spinning backwards about y: the friction impulse is
    // unchanged (still gross sliding), so w' = w0 + 5 mu v_n / R.
    const double mu = 0.3;
    const Material m = glass(1.0, mu);
    const double vn = 0.5;
    const double w0 = -500.0;
    const ImpactRecord r =
        runImpact(m, kObliqueRadius, true, {3.0, 0, -vn}, {0, w0, 0}, 1e-7, stepFor(m, vn));
    EXPECT_NEAR(r.angular_velocity_after.y, w0 + 5.0 * mu * vn / kObliqueRadius, 1e-5 * 375.0);
}

class StickingImpact : public ::testing::TestWithParam<double> {};

TEST_P(StickingImpact, SpringStoresAndReturnsEnergyWithoutCreatingAny) {
    // mu = 1000: the contact never slides. Elastic normal law, no damping: every loss is the
    // tangential spring's unloading (Mindlin-Deresiewicz), so
    //   E_final <= E_max <= E_0 (no energy created, up to the step's round-off), and
    //   E_final > E_rigid = E_0 - 2/7 * 1/2 m v_t^2, the energy left by a rigid no-slip (rolling)
    //   contact: the spring gave back part of what it stored.
    const double ratio = GetParam();
    const Material m = glass(1.0, 1000.0);
    const double vn = 0.5;
    const double vt = ratio * vn;
    const double mass = m.density * sphereVolume(kObliqueRadius);
    const double e0 = 0.5 * mass * (vn * vn + vt * vt);
    const ImpactRecord r =
        runImpact(m, kObliqueRadius, true, {vt, 0, -vn}, {}, 1e-7, stepFor(m, vn));
    const double inertia = 0.4 * mass * kObliqueRadius * kObliqueRadius;
    const double e_final =
        0.5 * mass * norm2(r.velocity_after) + 0.5 * inertia * norm2(r.angular_velocity_after);
    const double e_rigid = e0 - 2.0 / 7.0 * 0.5 * mass * vt * vt;
    // Velocity Verlet at 400 steps per contact: energy error measured below 2e-6 of E_0.
    EXPECT_LE(r.max_energy, e0 * (1.0 + 1e-5));
    EXPECT_LE(e_final, e0 * (1.0 + 1e-5));
    EXPECT_GT(e_final, e_rigid + 0.2 * (e0 - e_rigid));
    EXPECT_NEAR(r.velocity_after.z / vn, 1.0, 1e-5); // the normal law stays elastic
}

INSTANTIATE_TEST_SUITE_P(TangentialToNormalSpeed, StickingImpact,
                         ::testing::Values(0.05, 0.5, 1.0));

} // namespace
} // namespace tdem::test
