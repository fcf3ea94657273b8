#include "tdem/thermal/ConductanceGraph.hpp"

#include "tdem/contact/ContactGeometry.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/thermal/HeatFlow.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace tdem {
namespace {

// Three spheres in a row (0-1, 1-2 touching) and two walls: wall 0 isothermal at 400 K touching
// particles 0 and 2, wall 1 adiabatic touching particle 1.
struct Fixture {
    Particles particles;
    std::vector<Material> materials{Material{}, Material{}};
    PairContacts pairs;
    WallContacts wall_contacts;
    std::vector<WallThermalCondition> conditions{WallThermalCondition::fixed(400.0),
                                                 WallThermalCondition::adiabatic()};
    ConductanceGraph graph;

    Fixture() {
        materials[1].conductivity = 20.0;
        particles.add({0.0, 0.0, 0.0}, 0.002, 0, 300.0);
        particles.add({0.004, 0.0, 0.0}, 0.001, 1, 350.0);
        particles.add({0.008, 0.0, 0.0}, 0.002, 0, 500.0);
        particles.setDerived(materials);
        pairs.push(0, 1, 2e-6, {-1.0, 0.0, 0.0});
        pairs.push(1, 2, 1e-6, {-1.0, 0.0, 0.0});
        wall_contacts.push(0, 0, 1e-6, {0.0, 0.0, 1.0});
        wall_contacts.push(2, 0, 4e-6, {0.0, 0.0, 1.0});
        wall_contacts.push(1, 1, 1e-6, {0.0, 0.0, 1.0});
        build();
    }
    void build() { graph.build(particles, materials, pairs, wall_contacts, conditions, {}); }
};

// kiani-jalali, geometric radius, written out: r = 0.6846 / (2 kappa a), a = sqrt(2 R* delta).
double r(double kappa, double a) {
    return 0.6846 / (2.0 * kappa * a);
}

TEST(ConductanceGraph, ConductancesIncidenceAndTotals) {
    Fixture f;
    const ConductanceGraph& g = f.graph;
    ASSERT_EQ(g.pairCount(), 2u);
    ASSERT_EQ(g.wallLinkCount(), 2u); // the adiabatic contact is left out
    ASSERT_EQ(g.wallCount(), 2u);
    const double a01 = std::sqrt(2.0 * (0.002 * 0.001 / 0.003) * 2e-6);
    const double k01 = 1.0 / (r(205.0, a01) + r(20.0, a01));
    const double a12 = std::sqrt(2.0 * (0.002 * 0.001 / 0.003) * 1e-6);
    const double k12 = 1.0 / (r(20.0, a12) + r(205.0, a12));
    const double kw0 = 1.0 / r(205.0, std::sqrt(2.0 * 0.002 * 1e-6)); // R* = R_i at a wall
    const double kw2 = 1.0 / r(205.0, std::sqrt(2.0 * 0.002 * 4e-6));
    EXPECT_NEAR(g.pairConductance()[0], k01, 1e-14 * k01);
    EXPECT_NEAR(g.pairConductance()[1], k12, 1e-14 * k12);
    EXPECT_NEAR(g.wallLinkConductance()[0], kw0, 1e-14 * kw0);
    EXPECT_NEAR(g.wallLinkConductance()[1], kw2, 1e-14 * kw2);
    EXPECT_EQ(g.wallLinkParticle()[1], 2u);
    EXPECT_EQ(g.wallLinkTemperature(1), 400.0);

    // Particle 1's links: pair 0 as second (-1), pair 1 as first (+1).
    const auto off = g.incidenceOffsets();
    ASSERT_EQ(off.size(), 4u);
    EXPECT_EQ(off[1] - off[0], 2u); // pair 0 + wall link 0
    EXPECT_EQ(off[2] - off[1], 2u);
    EXPECT_EQ(off[3] - off[2], 2u);
    EXPECT_EQ(g.incidenceLinks()[off[1]], 0u);
    EXPECT_EQ(g.incidenceSigns()[off[1]], -1.0);
    EXPECT_EQ(g.incidenceLinks()[off[1] + 1], 1u);
    EXPECT_EQ(g.incidenceSigns()[off[1] + 1], 1.0);
    EXPECT_EQ(g.incidenceLinks()[off[2] + 1], 3u); // wall link 1 is link pairCount + 1
    EXPECT_NEAR(g.totalConductance()[1], k01 + k12, 1e-14 * k01);
    EXPECT_NEAR(g.totalConductance()[2], k12 + kw2, 1e-14 * kw2);

    // The conduction pass by hand.
    std::vector<double> flux(g.linkCount());
    std::vector<double> heat(3);
    std::vector<double> walls(2);
    const std::vector<double> source{0.0, 0.25, 0.0};
    computeHeatFlows(g, f.particles.temperature, source, flux, heat, walls);
    EXPECT_NEAR(heat[0], k01 * 50.0 + kw0 * 100.0, 1e-12);
    EXPECT_NEAR(heat[1], -k01 * 50.0 + k12 * 150.0 + 0.25, 1e-12);
    EXPECT_NEAR(heat[2], -k12 * 150.0 - kw2 * 100.0, 1e-12);
    EXPECT_NEAR(walls[0], kw0 * 100.0 - kw2 * 100.0, 1e-12);
    EXPECT_EQ(walls[1], 0.0);
}

TEST(ConductanceGraph, SwappingIAndJFlipsThePairFlow) {
    Fixture f;
    Fixture swapped;
    swapped.pairs.clear();
    swapped.pairs.push(1, 0, 2e-6, {1.0, 0.0, 0.0});
    swapped.pairs.push(2, 1, 1e-6, {1.0, 0.0, 0.0});
    swapped.build();
    std::vector<double> flux(f.graph.linkCount());
    std::vector<double> flux_swapped(f.graph.linkCount());
    std::vector<double> heat(3);
    std::vector<double> heat_swapped(3);
    std::vector<double> walls(2);
    computeHeatFlows(f.graph, f.particles.temperature, {}, flux, heat, walls);
    computeHeatFlows(swapped.graph, swapped.particles.temperature, {}, flux_swapped, heat_swapped,
                     walls);
    for (std::size_t l = 0; l < 2; ++l) {
        EXPECT_EQ(swapped.graph.pairConductance()[l], f.graph.pairConductance()[l]);
        EXPECT_NE(flux[l], 0.0);
        EXPECT_EQ(flux_swapped[l], -flux[l]);
    }
    for (std::size_t p = 0; p < 3; ++p) {
        EXPECT_NEAR(heat_swapped[p], heat[p], 1e-15 * std::abs(heat[p]));
    }
}

TEST(ConductanceGraph, RebuildKeepsStorageAndStampsTrackChanges) {
    Fixture f;
    const auto structure = f.graph.structureStamp();
    const auto values = f.graph.valueStamp();
    const double* pair_data = f.graph.pairConductance().data();
    const std::uint32_t* link_data = f.graph.incidenceLinks().data();
    f.build();
    EXPECT_EQ(f.graph.structureStamp(), structure);
    EXPECT_EQ(f.graph.valueStamp(), values);
    EXPECT_EQ(f.graph.pairConductance().data(), pair_data);
    EXPECT_EQ(f.graph.incidenceLinks().data(), link_data);

    // A wall temperature change is a right-hand side only.
    f.conditions[0].temperature = 450.0;
    f.build();
    EXPECT_EQ(f.graph.valueStamp(), values);
    EXPECT_EQ(f.graph.wallLinkTemperature(0), 450.0);

    // A new overlap changes values, not structure; storage stays.
    f.pairs.overlap[0] = 3e-6;
    f.build();
    EXPECT_EQ(f.graph.structureStamp(), structure);
    EXPECT_NE(f.graph.valueStamp(), values);
    EXPECT_EQ(f.graph.pairConductance().data(), pair_data);

    // Losing a pair changes the structure.
    f.pairs.clear();
    f.pairs.push(0, 1, 2e-6, {-1.0, 0.0, 0.0});
    f.build();
    EXPECT_NE(f.graph.structureStamp(), structure);
    EXPECT_EQ(f.graph.pairCount(), 1u);
    EXPECT_EQ(f.graph.pairConductance().data(), pair_data);

    // Making the adiabatic wall isothermal adds a wall link: values change.
    const auto before = f.graph.valueStamp();
    f.conditions[1] = WallThermalCondition::fixed(300.0);
    f.build();
    EXPECT_EQ(f.graph.wallLinkCount(), 3u);
    EXPECT_NE(f.graph.valueStamp(), before);
}

TEST(ConductanceGraph, BadInputsAreErrors) {
    Fixture f;
    f.conditions.resize(1);
    EXPECT_THROW(f.build(), Error);
    Fixture g;
    g.pairs.push(0, 7, 1e-6, {});
    EXPECT_THROW(g.build(), Error);
}

} // namespace
} // namespace tdem
