// Spheres of two materials and two sizes: every law conducts in series through the two bodies,
// which for laws of the form r = c / (kappa a) is the one-material conductance at the harmonic
// mean of the conductivities (docs/models.md, "Unlike pairs"); the swap of the two changes
// nothing; a wall contact takes the sphere's own conductivity.
#include "tdem/contact/ContactGeometry.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/thermal/ConductanceGraph.hpp"

#include <gtest/gtest.h>
#include <vector>

namespace tdem {
namespace {

/// The conductance of one pair of radii 2 and 1 mm, conductivities ki and kj, and of sphere i's
/// contact with an isothermal wall, under `law`.
std::pair<double, double> unlikePair(const ConductanceLaw& law, double ki, double kj) {
    std::vector<Material> materials(2);
    materials[0].conductivity = ki;
    materials[1].conductivity = kj;
    Particles p;
    p.add({0.0, 0.0, 0.002}, 0.002, 0, 300.0);
    p.add({0.0029999, 0.0, 0.002}, 0.001, 1, 300.0);
    p.setDerived(materials);
    PairContacts pairs;
    pairs.push(0, 1, 1e-7, {-1.0, 0.0, 0.0});
    WallContacts walls;
    walls.push(0, 0, 2e-7, {0.0, 0.0, 1.0});
    const std::vector<WallThermalCondition> conditions{WallThermalCondition::fixed(400.0)};
    ConductanceSettings settings;
    settings.law = law;
    ConductanceGraph graph;
    graph.build(p, materials, pairs, walls, conditions, settings);
    return {graph.pairConductance()[0], graph.wallLinkConductance()[0]};
}

TEST(UnlikePairs, EveryLawConductsAtTheHarmonicMeanOfTheConductivities) {
    constexpr double glass = 1.0;
    constexpr double steel = 16.0;
    constexpr double harmonic = 2.0 * glass * steel / (glass + steel);
    for (const std::string_view name : conductance_law_names) {
        const ConductanceLaw law = parseConductanceLaw(name);
        const auto [k_mixed, wall_glass] = unlikePair(law, glass, steel);
        const auto [k_swapped, wall_steel] = unlikePair(law, steel, glass);
        const auto [k_harmonic, wall_harmonic] = unlikePair(law, harmonic, harmonic);
        EXPECT_NEAR(k_mixed, k_harmonic, 1e-14 * k_harmonic) << name;
        EXPECT_NEAR(k_swapped, k_mixed, 1e-14 * k_mixed) << name;
        // The wall link is the sphere's alone: proportional to its conductivity.
        EXPECT_NEAR(wall_steel / wall_glass, steel / glass, 1e-13) << name;
        EXPECT_NEAR(wall_harmonic / wall_glass, harmonic / glass, 1e-13) << name;
    }
}

} // namespace
} // namespace tdem
