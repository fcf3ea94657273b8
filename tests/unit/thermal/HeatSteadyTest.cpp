#include "tdem/solver/HeatSteady.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

namespace tdem {
namespace {

// Particle 0 sits on an isothermal wall (450 K); particles 1 and 2 touch each other but nothing
// else (a floating pair); particle 3 touches nothing (a rattler).
struct Floating {
    Particles particles;
    std::vector<Material> materials{Material{}, Material{}};
    std::vector<WallThermalCondition> conditions{WallThermalCondition::fixed(450.0)};
    PairContacts pairs;
    WallContacts wall_contacts;
    ConductanceGraph graph;

    Floating() {
        materials[1].heat_capacity = 300.0; // unequal capacities make the mean non-trivial
        particles.add({0.0, 0.0, 0.002}, 0.002, 0, 300.0);
        particles.add({0.1, 0.0, 0.002}, 0.002, 0, 300.0);
        particles.add({0.104, 0.0, 0.002}, 0.002, 1, 400.0);
        particles.add({0.2, 0.0, 0.002}, 0.002, 0, 350.0);
        particles.setDerived(materials);
        pairs.push(1, 2, 1e-6, {-1.0, 0.0, 0.0});
        wall_contacts.push(0, 0, 1e-6, {0.0, 0.0, 1.0});
        graph.build(particles, materials, pairs, wall_contacts, conditions, {});
    }
};

TEST(HeatSteady, FloatingClustersKeepTheirMeanTemperature) {
    Floating f;
    const SteadyState steady = solveSteadyState(f.particles, f.graph);
    EXPECT_EQ(steady.floating_particles, 3u);
    EXPECT_NEAR(f.particles.temperature[0], 450.0, 1e-12);
    // C_1 : C_2 = 900 : 300, so the pair's mean is (3 * 300 + 1 * 400) / 4 = 325 K.
    EXPECT_NEAR(f.particles.temperature[1], 325.0, 1e-12);
    EXPECT_NEAR(f.particles.temperature[2], 325.0, 1e-12);
    EXPECT_NEAR(f.particles.temperature[3], 350.0, 1e-12);
    EXPECT_NEAR(steady.wall_heat_flow[0], 0.0, 1e-12);
}

TEST(HeatSteady, ASourceInAFloatingClusterHasNoSteadyState) {
    Floating f;
    f.particles.heat_source[3] = 0.1;
    EXPECT_THROW(solveSteadyState(f.particles, f.graph), Error);
}

TEST(HeatSteady, SourceOnAnchoredParticleLeavesThroughTheWall) {
    Floating f;
    f.particles.heat_source[0] = 0.25;
    const SteadyState steady = solveSteadyState(f.particles, f.graph);
    // T_0 = T_w + S / k_w: the whole source leaves through the wall.
    const double k_wall = f.graph.wallLinkConductance()[0];
    EXPECT_NEAR(f.particles.temperature[0], 450.0 + 0.25 / k_wall, 1e-9);
    EXPECT_NEAR(steady.wall_heat_flow[0], -0.25, 1e-12);
    EXPECT_NEAR(steady.source_heat_flow, 0.25, 1e-15);
}

TEST(HeatSteady, EffectiveConductivity) {
    // kappa_eff = Q L / (A dT) = 2 W * 0.1 m / (0.01 m^2 * 50 K) = 0.4 W/(m K).
    EXPECT_DOUBLE_EQ(effectiveConductivity(2.0, 0.1, 0.01, 50.0), 0.4);
    EXPECT_THROW(effectiveConductivity(2.0, 0.1, 0.0, 50.0), Error);
    EXPECT_THROW(effectiveConductivity(2.0, 0.1, 0.01, 0.0), Error);
}

} // namespace
} // namespace tdem
