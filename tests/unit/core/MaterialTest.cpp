#include "tdem/core/Material.hpp"

#include "tdem/core/Particles.hpp"

#include <gtest/gtest.h>
#include <vector>

namespace tdem {
namespace {

TEST(Material, RayleighTimeMatchesPaperTable1) {
    // Table 1 of the paper lists t_R = 2.39e-6 s for R = 2 mm, E = 5e10, sigma = 0.2, rho = 2500.
    // By hand: G = E / 2.4 = 2.0833e10, pi R sqrt(rho/G) = 2.1766e-6, / 0.90922 = 2.3939e-6.
    const Material glass;
    EXPECT_NEAR(rayleighTime(glass, 0.002), 2.3939e-6, 0.0001e-6);
}

TEST(Particles, DerivedMassInertiaAndHeatCapacity) {
    Particles p;
    p.add({0, 0, 0}, 0.002);
    const std::vector<Material> materials{Material{}};
    p.setDerived(materials);
    const double mass = 2500.0 * 4.0 / 3.0 * 3.14159265358979323846 * 8e-9;
    EXPECT_DOUBLE_EQ(p.massOf(0), mass);
    EXPECT_DOUBLE_EQ(1.0 / p.inv_inertia[0], 0.4 * mass * 4e-6);
    // ~0.0754 J/K (docs/models.md, "Particles and materials").
    EXPECT_DOUBLE_EQ(p.heatCapacityOf(0), 900.0 * mass);
}

TEST(Particles, PermuteMovesEveryArray) {
    Particles p;
    p.add({1, 0, 0}, 0.1, 0, 10.0);
    p.add({2, 0, 0}, 0.2, 0, 20.0);
    const std::vector<std::uint32_t> order{1, 0};
    p.permute(order);
    EXPECT_EQ(p.id[0], 1u);
    EXPECT_EQ(p.position[0].x, 2.0);
    EXPECT_EQ(p.radius[1], 0.1);
    EXPECT_EQ(p.temperature[1], 10.0);
}

} // namespace
} // namespace tdem
