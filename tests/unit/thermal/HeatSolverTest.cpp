#include "tdem/solver/HeatSolver.hpp"

#include "tdem/neighbor/ContactSearch.hpp"
#include "tdem/solver/HeatStability.hpp"
#include "tdem/thermal/ParallelThreshold.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <omp.h>
#include <random>
#include <string>
#include <vector>

namespace tdem {
namespace {

// Two equal Table 1 spheres with a known conductance, one of them also on an isothermal wall.
struct Pair {
    Particles particles;
    std::vector<Material> materials{Material{}};
    std::vector<WallThermalCondition> conditions{WallThermalCondition::fixed(500.0)};
    PairContacts pairs;
    WallContacts wall_contacts;
    ConductanceGraph graph;

    Pair() {
        particles.add({0.0, 0.0, 0.002}, 0.002, 0, 300.0);
        particles.add({0.004, 0.0, 0.002}, 0.002, 0, 400.0);
        particles.setDerived(materials);
        pairs.push(0, 1, 4e-6, {-1.0, 0.0, 0.0});
        wall_contacts.push(0, 0, 1e-6, {0.0, 0.0, 1.0});
        graph.build(particles, materials, pairs, wall_contacts, conditions, {});
    }
};

double expectedBound() {
    // kiani-jalali, geometric: k = 2 kappa a / 0.6846 for equal spheres (a = sqrt(R delta)), and
    // 2 kappa a_w / 0.6846 for the wall (a_w = sqrt(2 R delta_w)). C = 4/3 pi R^3 rho c_p.
    const double kappa = 205.0;
    const double k_pair = kappa * std::sqrt(0.002 * 4e-6) / 0.6846;
    const double k_wall = 2.0 * kappa * std::sqrt(2.0 * 0.002 * 1e-6) / 0.6846;
    const double c = 4.0 / 3.0 * std::numbers::pi * 8e-9 * 2500.0 * 900.0;
    return c / (k_pair + k_wall); // particle 0 has both
}

TEST(HeatStability, BoundIsMinCapacityOverTotalConductance) {
    Pair p;
    EXPECT_NEAR(explicitStableTimeStep(p.graph, p.particles), expectedBound(),
                1e-14 * expectedBound());
    ConductanceGraph empty;
    Particles none;
    empty.build(none, p.materials, PairContacts{}, WallContacts{}, p.conditions, {});
    EXPECT_TRUE(std::isinf(explicitStableTimeStep(empty, none)));
}

TEST(HeatSolver, ExplicitRefusesStepsAboveTheBoundAndSaysWhy) {
    Pair p;
    HeatSolver solver;
    const double bound = expectedBound();
    EXPECT_NO_THROW(solver.step(p.particles, p.graph, 0.99 * bound));
    try {
        solver.step(p.particles, p.graph, 2.0 * bound);
        FAIL() << "no exception";
    } catch (const Error& e) {
        const std::string message = e.what();
        // The message carries both numbers, 6 significant digits each.
        char bound_text[32];
        std::snprintf(bound_text, sizeof bound_text, "%.6g", bound);
        char dt_text[32];
        std::snprintf(dt_text, sizeof dt_text, "%.6g", 2.0 * bound);
        EXPECT_NE(message.find(bound_text), std::string::npos) << message;
        EXPECT_NE(message.find(dt_text), std::string::npos) << message;
    }
}

TEST(HeatSolver, ExplicitBoundFollowsTheNetworkAndTheCapacities) {
    // The solver keeps the bound between steps; a stiffer network or a lighter sphere must be
    // checked again. A larger overlap raises k (k ~ sqrt(delta)); a smaller sphere lowers C.
    Pair p;
    HeatSolver solver;
    const double dt = 0.9 * expectedBound();
    solver.step(p.particles, p.graph, dt);
    p.pairs.overlap[0] = 16e-6; // k_pair doubles
    p.graph.build(p.particles, p.materials, p.pairs, p.wall_contacts, p.conditions, {});
    EXPECT_THROW(solver.step(p.particles, p.graph, dt), Error);
    p.pairs.overlap[0] = 4e-6;
    p.graph.build(p.particles, p.materials, p.pairs, p.wall_contacts, p.conditions, {});
    solver.step(p.particles, p.graph, dt);
    // The same network with particle 1 a quarter of the volume (C / 4; its links as before, as
    // the graph was built): only the capacities tell.
    p.particles.radius[1] *= std::cbrt(0.25);
    EXPECT_THROW(solver.step(p.particles, p.graph, dt), Error);
}

TEST(HeatSolver, WarnOnlyPolicyWarnsOncePerNetworkAndSteps) {
    Pair p;
    HeatSettings settings;
    settings.stability = StabilityPolicy::warn;
    std::vector<std::string> warnings;
    settings.warn = [&](const std::string& m) { warnings.push_back(m); };
    HeatSolver solver(settings);
    const double before = p.particles.temperature[1];
    solver.step(p.particles, p.graph, 1.5 * expectedBound());
    solver.step(p.particles, p.graph, 1.5 * expectedBound());
    EXPECT_EQ(warnings.size(), 1u);
    EXPECT_NE(p.particles.temperature[1], before);
}

TEST(HeatSolver, ImplicitReusesItsFactorisation) {
    Pair p;
    HeatSettings settings;
    settings.method = HeatMethod::backward_euler;
    HeatSolver solver(settings);
    for (int s = 0; s < 5; ++s) {
        solver.step(p.particles, p.graph, 10.0);
    }
    EXPECT_EQ(solver.factorizationCount(), 1u);
    // Rebuilding an unchanged network keeps it; a new dt or new overlaps do not.
    p.graph.build(p.particles, p.materials, p.pairs, p.wall_contacts, p.conditions, {});
    solver.step(p.particles, p.graph, 10.0);
    EXPECT_EQ(solver.factorizationCount(), 1u);
    solver.step(p.particles, p.graph, 5.0);
    EXPECT_EQ(solver.factorizationCount(), 2u);
    p.pairs.overlap[0] = 5e-6;
    p.graph.build(p.particles, p.materials, p.pairs, p.wall_contacts, p.conditions, {});
    solver.step(p.particles, p.graph, 5.0);
    EXPECT_EQ(solver.factorizationCount(), 3u);
    // Backward Euler at dt >> every time constant (~C / k ~ 1 s) lands on the steady state, both
    // at 500 K: each step leaves ~1 / (1 + dt / 10 s) = 1e-5 of the distance, two leave 2e-8 K;
    // the booked update adds the flows' round-off times dt / C: 1e-14 W * 1.3e7 s K/J ~ 1e-7 K.
    solver.step(p.particles, p.graph, 1e6);
    solver.step(p.particles, p.graph, 1e6);
    EXPECT_NEAR(p.particles.temperature[0], 500.0, 1e-6);
    EXPECT_NEAR(p.particles.temperature[1], 500.0, 1e-6);
}

TEST(HeatSolver, ExplicitTemperaturesDoNotDependOnThreadCount) {
    // A jittered 11 x 11 x 11 bed with random temperatures: 1331 particles and ~4000 links, above
    // thermal_parallel_min_items, so two threads split every loop.
    const auto run = [](int threads) {
        Particles particles;
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> jitter(-1e-6, 1e-6);
        std::uniform_real_distribution<double> temperature(300.0, 500.0);
        for (int k = 0; k < 11; ++k) {
            for (int j = 0; j < 11; ++j) {
                for (int i = 0; i < 11; ++i) {
                    particles.add({i * 0.003998 + jitter(rng), j * 0.003998 + jitter(rng),
                                   0.002 - 1e-6 + k * 0.003998 + jitter(rng)},
                                  0.002, 0, temperature(rng));
                }
            }
        }
        const std::vector<Material> materials{Material{}};
        particles.setDerived(materials);
        Walls walls = cylinderContainer(1.0, 0.002 * 2 + 10 * 0.003998 - 1e-6);
        PairContacts pairs;
        WallContacts wall_contacts;
        findContacts(particles, walls, pairs, wall_contacts);
        const std::vector<WallThermalCondition> conditions{WallThermalCondition::fixed(500.0),
                                                           WallThermalCondition::adiabatic(),
                                                           WallThermalCondition::fixed(300.0)};
        const int saved = omp_get_max_threads();
        omp_set_num_threads(threads);
        ConductanceGraph graph;
        graph.build(particles, materials, pairs, wall_contacts, conditions, {});
        HeatSolver solver;
        const double dt = 0.9 * explicitStableTimeStep(graph, particles);
        for (int s = 0; s < 30; ++s) {
            solver.step(particles, graph, dt);
        }
        omp_set_num_threads(saved);
        EXPECT_GT(pairs.size(), 3000u);
        EXPECT_GE(static_cast<std::int64_t>(particles.size()), thermal_parallel_min_items);
        return std::pair{particles.temperature, solver.balance().wall_heat_in};
    };
    const auto one = run(1);
    const auto two = run(2);
    ASSERT_EQ(one.first.size(), two.first.size());
    for (std::size_t p = 0; p < one.first.size(); ++p) {
        ASSERT_EQ(one.first[p], two.first[p]) << p; // bitwise
    }
    EXPECT_EQ(one.second, two.second);
}

TEST(HeatSolver, BadStepsAndMismatchedNetworksAreErrors) {
    Pair p;
    HeatSolver solver;
    EXPECT_THROW(solver.step(p.particles, p.graph, 0.0), Error);
    EXPECT_THROW(solver.step(p.particles, p.graph, -1.0), Error);
    p.particles.add({1.0, 0.0, 0.0}, 0.002);
    p.particles.setDerived(p.materials);
    EXPECT_THROW(solver.step(p.particles, p.graph, 1e-3), Error);
}

TEST(HeatSettings, MethodNames) {
    EXPECT_EQ(parseHeatMethod("explicit"), HeatMethod::explicit_euler);
    EXPECT_EQ(parseHeatMethod("implicit"), HeatMethod::backward_euler);
    EXPECT_EQ(parseHeatMethod("backward-euler"), HeatMethod::backward_euler);
    EXPECT_EQ(parseHeatMethod("crank-nicolson"), HeatMethod::crank_nicolson);
    EXPECT_EQ(heatMethodName(HeatMethod::crank_nicolson), "crank-nicolson");
    EXPECT_THROW(parseHeatMethod("rk4"), Error);
}

} // namespace
} // namespace tdem
