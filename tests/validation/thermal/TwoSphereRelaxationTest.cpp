// Two touching spheres exchange heat through one conductance k: the difference T1 - T2 decays as
// exp(-k (1/C1 + 1/C2) t) and C1 T1 + C2 T2 is conserved. Checked for every law and every
// integrator, with the convergence order each integrator must show.
#include "ThermalBeds.hpp"
#include "tdem/solver/HeatBalance.hpp"
#include "tdem/solver/HeatSolver.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace tdem {
namespace {

// Unequal spheres of unequal materials, so that both half-resistances and both capacities differ.
constexpr double radius_1 = 0.002;
constexpr double radius_2 = 0.0015;
constexpr double pair_overlap_two_spheres = 2e-6;
constexpr double t1_initial = 500.0;
constexpr double t2_initial = 300.0;

test::Bed twoSpheres(const std::string& law, ContactRadiusModel radius_model) {
    test::Bed bed;
    bed.materials = {test::material(205.0, 900.0), test::material(40.0, 450.0, 7800.0)};
    bed.particles.add({0.0, 0.0, 0.0}, radius_1, 0, t1_initial);
    bed.particles.add({radius_1 + radius_2 - pair_overlap_two_spheres, 0.0, 0.0}, radius_2, 1,
                      t2_initial);
    bed.build({parseConductanceLaw(law), radius_model});
    return bed;
}

// k from docs/models.md, "Contact radius" and "Conductance laws": a = sqrt(f R* delta),
// k = 1 / (r(kappa_1, a) + r(kappa_2, a)).
double referenceConductance(const std::string& law, ContactRadiusModel radius_model) {
    const double effective_radius = radius_1 * radius_2 / (radius_1 + radius_2);
    const double f = radius_model == ContactRadiusModel::geometric ? 2.0 : 1.0;
    const double a = std::sqrt(f * effective_radius * pair_overlap_two_spheres);
    return 1.0 / (test::referenceHalfResistance(law, 205.0, a) +
                  test::referenceHalfResistance(law, 40.0, a));
}

struct Relaxation {
    double difference; // T1 - T2 at the end
    double error;      // against the exact exponential
    double rate;       // k (1/C1 + 1/C2) [1/s]
};

Relaxation relax(const std::string& law, HeatMethod method, double dt_over_tau, double t_over_tau) {
    test::Bed bed = twoSpheres(law, ContactRadiusModel::geometric);
    const double c1 = bed.particles.heatCapacityOf(0);
    const double c2 = bed.particles.heatCapacityOf(1);
    const double k = referenceConductance(law, ContactRadiusModel::geometric);
    const double rate = k * (1.0 / c1 + 1.0 / c2);
    HeatSettings settings;
    settings.method = method;
    HeatSolver solver(settings);
    const double tau = 1.0 / rate;
    const auto steps = static_cast<int>(std::lround(t_over_tau / dt_over_tau));
    for (int s = 0; s < steps; ++s) {
        solver.step(bed.particles, bed.graph, dt_over_tau * tau);
    }
    const double difference = bed.particles.temperature[0] - bed.particles.temperature[1];
    const double exact = (t1_initial - t2_initial) * std::exp(-t_over_tau);
    // Heat only moves between the two: C1 T1 + C2 T2 is conserved to round-off (~1e-16 of it).
    EXPECT_NEAR(c1 * bed.particles.temperature[0] + c2 * bed.particles.temperature[1],
                c1 * t1_initial + c2 * t2_initial, 1e-13 * (c1 + c2) * t1_initial);
    return {difference, difference - exact, rate};
}

TEST(TwoSphereRelaxation, PairConductanceMatchesSpecFormulaForEveryLawAndRadius) {
    for (const auto& law : test::allLawNames()) {
        for (const auto model : {ContactRadiusModel::geometric, ContactRadiusModel::hertz}) {
            const test::Bed bed = twoSpheres(law, model);
            ASSERT_EQ(bed.graph.pairCount(), 1u);
            // findContacts recomputes the overlap from positions of ~4e-3 m: an ulp there (~1e-18
            // m) is 4e-13 of the 2e-6 m overlap, 2e-13 of sqrt(overlap).
            EXPECT_NEAR(bed.graph.pairConductance()[0], referenceConductance(law, model),
                        1e-12 * referenceConductance(law, model))
                << law;
        }
    }
}

TEST(TwoSphereRelaxation, ExplicitIsFirstOrderAndMatchesItsRecurrence) {
    for (const auto& law : test::allLawNames()) {
        // Forward Euler multiplies the difference by (1 - rate dt) each step, exactly.
        const Relaxation fine = relax(law, HeatMethod::explicit_euler, 0.01, 1.0);
        const double recurrence = (t1_initial - t2_initial) * std::pow(1.0 - 0.01, 100);
        EXPECT_NEAR(fine.difference, recurrence, 1e-10 * recurrence) << law;
        // Leading error at t = tau: -(rate dt / 2) (rate t) e^{-1} dT0 = -0.368 K; the exact
        // (1 - x)^(1/x) gives -0.3694 K, so 0.005 K covers the next order.
        EXPECT_NEAR(fine.error, -0.005 * 200.0 * std::exp(-1.0), 0.005) << law;
        const Relaxation finer = relax(law, HeatMethod::explicit_euler, 0.005, 1.0);
        EXPECT_NEAR(fine.error / finer.error, 2.0, 0.02) << law;
    }
}

TEST(TwoSphereRelaxation, BackwardEulerIsFirstOrderAtLargeSteps) {
    for (const auto& law : test::allLawNames()) {
        // dt = tau / 2 is above half the explicit bound min C / k (> tau here), a step where
        // forward Euler already oscillates. BE multiplies by (1 + rate dt)^-1 each step, exactly.
        const Relaxation coarse = relax(law, HeatMethod::backward_euler, 0.5, 2.0);
        EXPECT_NEAR(coarse.difference, 200.0 * std::pow(1.5, -4.0), 1e-10 * 200.0) << law;
        const Relaxation fine = relax(law, HeatMethod::backward_euler, 0.05, 2.0);
        const Relaxation finer = relax(law, HeatMethod::backward_euler, 0.025, 2.0);
        // Leading error at t = 2 tau: +(rate dt / 2) (rate t) e^{-2} dT0 = 1.353 K; the exact
        // (1 + x)^(-2/x) gives 1.342 K, within 1%: 2% covers it.
        EXPECT_NEAR(fine.error, 0.025 * 2.0 * std::exp(-2.0) * 200.0, 0.02 * fine.error) << law;
        EXPECT_NEAR(fine.error / finer.error, 2.0, 0.02) << law;
    }
}

TEST(TwoSphereRelaxation, CrankNicolsonIsSecondOrder) {
    for (const auto& law : test::allLawNames()) {
        const Relaxation coarse = relax(law, HeatMethod::crank_nicolson, 0.5, 2.0);
        EXPECT_NEAR(coarse.difference, 200.0 * std::pow(0.75 / 1.25, 4.0), 1e-10 * 200.0) << law;
        const Relaxation fine = relax(law, HeatMethod::crank_nicolson, 0.1, 2.0);
        const Relaxation finer = relax(law, HeatMethod::crank_nicolson, 0.05, 2.0);
        // Leading error at t: -((rate dt)^2 / 12) (rate t) e^{-rate t} dT0 = -0.04511 K; the
        // exact ((1 - x/2) / (1 + x/2))^(2/x) gives -0.04514 K: 1% is ample.
        EXPECT_NEAR(fine.error, -0.01 / 12.0 * 2.0 * std::exp(-2.0) * 200.0,
                    0.01 * std::abs(fine.error))
            << law;
        EXPECT_NEAR(fine.error / finer.error, 4.0, 0.02) << law;
    }
}

} // namespace
} // namespace tdem
