// Radiation between two spheres and between a sphere and a wall (thermal/Radiation.hpp): the
// linearised conductance against the exact grey two-surface exchange with a view factor
// integrated here over the cone the smaller sphere's centre sees the larger one in.

#include "tdem/thermal/Radiation.hpp"

#include "tdem/thermal/ConductanceGraph.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace tdem {
namespace {

constexpr double kRadiationSigma = 5.670374419e-8;

/// The fraction of the directions from a point that hit a sphere of radius `r` whose centre is
/// `d` away: the solid angle of its cone over 4 pi, by Simpson's rule in the polar angle.
double coneFraction(double r, double d) {
    const double half_angle = std::asin(r / d);
    constexpr int kIntervals = 2000;
    const double h = half_angle / kIntervals;
    double sum = 0.0;
    for (int k = 0; k <= kIntervals; ++k) {
        const double weight = (k == 0 || k == kIntervals) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
        sum += weight * std::sin(k * h);
    }
    return 2.0 * std::numbers::pi * sum * h / 3.0 / (4.0 * std::numbers::pi);
}

/// The exact (not linearised) grey exchange [W] from i at ti to j at tj through the pair's
/// two-surface network, with the view factor of the smaller sphere's centre and reciprocity.
double exactExchange(double ri, double rj, double ei, double ej, double distance, double ti,
                     double tj) {
    const double small = std::min(ri, rj);
    const double a_small = 4.0 * std::numbers::pi * small * small;
    const double resistance = (1.0 - ei) / (ei * 4.0 * std::numbers::pi * ri * ri) +
                              1.0 / (a_small * coneFraction(std::max(ri, rj), distance)) +
                              (1.0 - ej) / (ej * 4.0 * std::numbers::pi * rj * rj);
    return kRadiationSigma * (std::pow(ti, 4) - std::pow(tj, 4)) / resistance;
}

TEST(Radiation, TwoSpheresAgainstTheExactGreyExchange) {
    RadiationExchange radiation;
    radiation.temperature = 800.0;
    const double dt = 8.0; // T_i, T_j = 800 +- 4 K
    for (const double gap : {-1e-6, 0.0, 1e-4, 5e-4}) {
        const double ri = 0.002;
        const double rj = 0.0025;
        const double g = radiation.pair(ri, rj, 0.8, 0.6, gap);
        const double q = exactExchange(ri, rj, 0.8, 0.6, ri + rj + gap, 804.0, 796.0);
        // sigma (T_i^4 - T_j^4) = 4 sigma T_r^3 dT (1 + (dT / 2 T_r)^2) for T_i, T_j = T_r +- dT/2.
        const double x = 0.5 * dt / radiation.temperature;
        EXPECT_NEAR(q / (g * dt), 1.0 + x * x, 1e-10) << "gap " << gap;
    }
    // Symmetric, nothing without emissivity or beyond the reach (half the smaller radius).
    EXPECT_EQ(radiation.pair(0.002, 0.0025, 0.8, 0.6, 1e-4),
              radiation.pair(0.0025, 0.002, 0.6, 0.8, 1e-4));
    EXPECT_EQ(radiation.pair(0.002, 0.002, 0.0, 0.8, 0.0), 0.0);
    EXPECT_EQ(radiation.pair(0.002, 0.002, 0.8, 0.8, 0.001), 0.0);
    EXPECT_GT(radiation.pair(0.002, 0.002, 0.8, 0.8, 0.000999), 0.0);
}

TEST(Radiation, TouchingEqualBlackSpheres) {
    // Black spheres: G = 4 sigma T^3 A F with F = (1 - sqrt(3) / 2) / 2 = 0.0670 at contact.
    RadiationExchange radiation;
    radiation.temperature = 1000.0;
    const double r = 0.003;
    const double expected = 4.0 * kRadiationSigma * 1e9 * 4.0 * std::numbers::pi * r * r *
                            (1.0 - std::sqrt(3.0) / 2.0) / 2.0;
    EXPECT_NEAR(radiation.pair(r, r, 1.0, 1.0, 0.0) / expected, 1.0, 1e-14);
}

TEST(Radiation, AWallIsTheSpheresMirrorImage) {
    RadiationExchange radiation;
    radiation.temperature = 700.0;
    radiation.wall_emissivity = 0.5;
    const double r = 0.002;
    for (const double gap : {-2e-7, 3e-4}) {
        const double q = exactExchange(r, r, 0.9, 0.5, 2.0 * (r + gap), 701.0, 699.0);
        EXPECT_NEAR(q / (2.0 * radiation.wall(r, 0.9, gap)), 1.0 + 1.0 / (700.0 * 700.0), 1e-10);
    }
    EXPECT_EQ(radiation.wall(r, 0.9, 0.5 * r), 0.0);
    radiation.wall_emissivity = 0.0;
    EXPECT_EQ(radiation.wall(r, 0.9, 0.0), 0.0);
}

TEST(Radiation, TheNetworkAddsItBesideTheContact) {
    // Two touching spheres and one 0.2 R from the second: solid + radiation, radiation alone.
    const double r = 0.002;
    Particles p;
    p.add({0.0, 0.0, 0.0}, r, 0, 300.0);
    p.add({2.0 * r - 1e-7, 0.0, 0.0}, r, 0, 300.0);
    p.add({4.2 * r - 1e-7, 0.0, 0.0}, r, 0, 300.0);
    Material m;
    m.emissivity = 0.7;
    const std::vector<Material> materials{m};
    PairContacts pairs;
    pairs.push(0, 1, 1e-7, {1.0, 0.0, 0.0});
    pairs.push(1, 2, -0.2 * r, {1.0, 0.0, 0.0});
    ConductanceSettings settings;
    settings.radiation = RadiationExchange{};
    ConductanceGraph graph;
    graph.build(p, materials, pairs, WallContacts{}, {}, settings);
    ConductanceGraph vacuum;
    PairContacts touching;
    touching.push(0, 1, 1e-7, {1.0, 0.0, 0.0});
    vacuum.build(p, materials, touching, WallContacts{}, {}, ConductanceSettings{});
    const RadiationExchange& rad = *settings.radiation;
    EXPECT_DOUBLE_EQ(graph.pairConductance()[0],
                     vacuum.pairConductance()[0] + rad.pair(r, r, 0.7, 0.7, -1e-7));
    EXPECT_GT(graph.pairConductance()[1], 0.0);
    EXPECT_EQ(graph.pairConductance()[1], rad.pair(r, r, 0.7, 0.7, 0.2 * r));
}

TEST(Radiation, TheLinksReachTheLargerOfGasAndRadiation) {
    ConductanceSettings settings;
    EXPECT_EQ(linkReach(settings), 0.0);
    settings.radiation = RadiationExchange{};
    EXPECT_EQ(linkReach(settings), RadiationExchange::reach);
    settings.gas = GasGap{};
    settings.gas->cutoff = 0.8;
    EXPECT_EQ(linkReach(settings), 0.8);
}

} // namespace
} // namespace tdem
