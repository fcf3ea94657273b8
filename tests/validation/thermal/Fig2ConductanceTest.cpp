// The paper's Fig. 2 comparison of pair conductances for two equal Table 1 spheres pressed with a
// normal force F. With zeta = (3 F (1 - sigma^2) R / (4 E))^(1/3) (the Hertz contact radius):
//   BOB (Eq. 34)       k = 2 kappa zeta
//   A-B, Ott (Eq. 35)  k = pi / (2 beta) kappa zeta, beta = 0.899, 0.952
//   kiani-jalali (40)  k = -kappa a_g / lambda, a_g = sqrt(2) zeta: 2.0657 kappa zeta (the
//                      paper rounds to 2.066), so k_KJ / k_BOB = sqrt(2) / (2 * 0.6846) = 1.0329.
// Here the overlap comes from the force through static Hertz, F = 4/3 E* sqrt(R*) delta^(3/2),
// and the conductance from the network built on that overlap; zeta is computed from F directly.
#include "ThermalBeds.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace tdem {
namespace {

constexpr double fig2_radius = 0.002; // Table 1
constexpr double youngs = 5.0e10;
constexpr double poisson = 0.2;
constexpr double kappa_fig2 = 205.0;

double pairConductance(double force, const std::string& law, ContactRadiusModel model) {
    const double e_star = youngs / (2.0 * (1.0 - poisson * poisson));
    const double r_star = 0.5 * fig2_radius;
    const double overlap = std::pow(force / (4.0 / 3.0 * e_star * std::sqrt(r_star)), 2.0 / 3.0);
    test::Bed bed;
    bed.materials = {Material{}};
    bed.particles.add({0.0, 0.0, 0.0}, fig2_radius);
    bed.particles.add({2.0 * fig2_radius - overlap, 0.0, 0.0}, fig2_radius);
    bed.build({parseConductanceLaw(law), model});
    EXPECT_EQ(bed.graph.pairCount(), 1u);
    return bed.graph.pairConductance()[0];
}

double zeta(double force) {
    return std::cbrt(3.0 * force * (1.0 - poisson * poisson) * fig2_radius / (4.0 * youngs));
}

TEST(Fig2Conductance, LawsMatchTheirClosedFormsOverTheLoadRange) {
    // Figure 2's loads span about 1e-1 ... 1e4 N. The closed forms hold to round-off (the overlap
    // goes through pow/cbrt once each way: ~1e-15); 1e-12 leaves room.
    for (const double force : {0.1, 1.0, 10.0, 100.0, 1000.0, 10000.0}) {
        const double z = zeta(force);
        const double bob = pairConductance(force, "batchelor-obrien", ContactRadiusModel::hertz);
        const double ab = pairConductance(force, "argento-bouvard", ContactRadiusModel::hertz);
        const double ott = pairConductance(force, "ott", ContactRadiusModel::hertz);
        const double kj = pairConductance(force, "kiani-jalali", ContactRadiusModel::geometric);
        EXPECT_NEAR(bob, 2.0 * kappa_fig2 * z, 1e-12 * bob) << force;
        EXPECT_NEAR(ab, std::numbers::pi / (2.0 * 0.899) * kappa_fig2 * z, 1e-12 * ab) << force;
        EXPECT_NEAR(ott, std::numbers::pi / (2.0 * 0.952) * kappa_fig2 * z, 1e-12 * ott) << force;
        EXPECT_NEAR(kj / bob, std::sqrt(2.0) / (2.0 * 0.6846), 1e-12) << force;
        // The paper's rounded Eq. 40 coefficient, 2.066 (three decimals: +-5e-4).
        EXPECT_NEAR(kj / (kappa_fig2 * z), 2.066, 5e-4) << force;
        // Fig. 2b's dimensionless axes: xi = kappa R / (2 k) against R / zeta; for BOB
        // xi zeta / R = 1/4 exactly.
        EXPECT_NEAR(kappa_fig2 * fig2_radius / (2.0 * bob) * z / fig2_radius, 0.25, 1e-12) << force;
    }
}

TEST(Fig2Conductance, MagnitudeMatchesSpecTimeScaleNote) {
    // docs/models.md, "Physical time scale": a contact conducts about 0.01-0.1 W/K for Table 1's
    // values. BOB at 1 N:
    // zeta = (3 * 0.96 * 0.002 / 2e11)^(1/3) = 3.066e-5 m, k = 2 * 205 * zeta = 0.01257 W/K.
    EXPECT_NEAR(pairConductance(1.0, "batchelor-obrien", ContactRadiusModel::hertz), 0.01257, 5e-5);
}

} // namespace
} // namespace tdem
