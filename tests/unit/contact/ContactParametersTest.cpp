#include "tdem/contact/ContactParameters.hpp"

#include "tdem/core/Material.hpp"

#include <gtest/gtest.h>
#include <vector>

namespace tdem {
namespace {

TEST(ContactParameters, DampingRatioOfElasticContactIsZero) {
    EXPECT_EQ(dampingRatio(1.0), 0.0);
}

TEST(ContactParameters, DampingRatioMatchesHandValue) {
    // e = 0.865: ln e = -0.14502577205025774 (40-digit decimal arithmetic),
    // alpha = sqrt(5) * 0.145025772 / sqrt(pi^2 + 0.0210324746) = 0.32428748 / 3.14493829
    //       = 0.10311410095713041.
    EXPECT_NEAR(dampingRatio(0.865), 0.10311410095713041, 2e-16);
    // e -> 0 is the critically damped limit alpha -> sqrt(5); e = 1e-12 is close to it:
    // ln e = -27.631021, alpha = sqrt(5) * 27.631021 / sqrt(9.8696044 + 763.47333) = 2.2217535.
    EXPECT_NEAR(dampingRatio(1e-12), 2.2217535, 1e-7);
}

TEST(ContactParameters, IdenticalMaterialsMix) {
    Material m;
    m.youngs_modulus = 7.0e9;
    m.poisson_ratio = 0.3;
    const ContactParameters p = mixMaterials(m, m);
    // E* = E / (2 (1 - s^2)), G* = E / (4 (2 - s)(1 + s)) for two equal bodies.
    EXPECT_NEAR(p.effective_modulus, 7.0e9 / (2.0 * 0.91), 1e-15 * 7.0e9);
    EXPECT_NEAR(p.effective_shear_modulus, 7.0e9 / (4.0 * 1.7 * 1.3), 1e-15 * 7.0e9);
    EXPECT_EQ(p.damping_ratio, dampingRatio(m.restitution));
    EXPECT_EQ(p.friction, m.friction);
}

TEST(ContactParameters, PaperGlassValues) {
    // Table 1: E 5e10, sigma 0.2 -> E* = 5e10 / 1.92 = 2.6041667e10, G* = 5e10 / 8.64 = 5.787037e9.
    const ContactParameters p = mixMaterials(Material{}, Material{});
    EXPECT_NEAR(p.effective_modulus, 2.6041667e10, 1e3);
    EXPECT_NEAR(p.effective_shear_modulus, 5.787037e9, 1e3);
}

TEST(ContactParameters, DissimilarMaterialsMixAndTakeTheSofterLoss) {
    Material glass;
    Material steel;
    steel.youngs_modulus = 2.0e11;
    steel.poisson_ratio = 0.3;
    steel.restitution = 0.6;
    steel.friction = 0.5;
    // 1/E* = 0.96/5e10 + 0.91/2e11 = 1.92e-11 + 4.55e-12 = 2.375e-11 -> E* = 4.2105263e10.
    // 1/G* = 2*1.8*1.2/5e10 + 2*1.7*1.3/2e11 = 8.64e-11 + 2.21e-11 = 1.085e-10 -> 9.2165899e9.
    const ContactParameters p = mixMaterials(glass, steel);
    EXPECT_NEAR(p.effective_modulus, 4.2105263e10, 1e3);
    EXPECT_NEAR(p.effective_shear_modulus, 9.2165899e9, 1e2);
    EXPECT_EQ(p.damping_ratio, dampingRatio(0.6));
    EXPECT_EQ(p.friction, 0.3);
    // The table is symmetric and indexed by type pair.
    const std::vector<Material> materials{glass, steel};
    const ContactTable table(materials);
    ASSERT_EQ(table.types(), 2u);
    EXPECT_EQ(table(0, 1).effective_modulus, table(1, 0).effective_modulus);
    EXPECT_EQ(table(0, 1).effective_shear_modulus, table(1, 0).effective_shear_modulus);
    EXPECT_EQ(table(1, 1).friction, 0.5);
    EXPECT_NEAR(table(1, 1).effective_modulus, 2.0e11 / 1.82, 1e-3);
}

} // namespace
} // namespace tdem
