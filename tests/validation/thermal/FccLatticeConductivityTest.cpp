// An FCC lattice of equal spheres, [001] along z, every nearest-neighbour pair overlapping by the
// same delta, between an isothermal bottom wall and top plate. Nearest-neighbour distance
// b = 2R - delta, cube edge a = sqrt(2) b, (001) layer spacing h = a/2 = b/sqrt(2). Each (001)
// layer is a square net of spacing b (x, y here along [110] and [1-10]); consecutive layers are
// shifted by (b/2, b/2), so a sphere has 4 in-plane neighbours at (+-b, 0, 0), (0, +-b, 0) and 4
// in each adjacent layer at (+-b/2, +-b/2, +-h), all at distance b. Only the contacts tilted at 45
// degrees link layers: a contact of length b advances the heat only h = b/sqrt(2).
//
// The lateral boundary (no periodicity in the solver): the "B" layers (even k, wall layers
// included, nz odd) hold (n-1)^2 spheres at ((p+1/2) b, (q+1/2) b), the "A" layers (odd k) n^2 at
// (p b, q b). Every B sphere then has exactly 4 neighbours above and 4 below (or the wall); an A
// sphere has m in {1, 2, 4} above and the same m below, since layers k-1 and k+1 are the same
// set. Try every layer isothermal with equal drops d between layers and d_w at each wall: an A or
// interior B sphere balances m k_p d against m k_p d, a wall sphere k_w d_w against 4 k_p d, so
// k_w d_w = 4 k_p d solves the network, and it is the solution (a connected Dirichlet problem has
// one). In-plane bonds carry nothing. The heat crosses each layer gap through 4 (n-1)^2 bonds,
// so per wall sphere the circuit is wall link, (nz - 1) gaps of conductance 4 k_p, wall link:
//     k_p = 1/(2 r(a_p)),  k_w = 1/r(a_w),  R_col = 2 r(a_w) + (nz - 1) r(a_p) / 2,
//     Q = (n-1)^2 dT / R_col,  A = (n-1)^2 b^2 (a (001) net has one sphere per b^2),
//     L = 2 (R - delta_w) + (nz - 1) h,  kappa_eff = Q L / (A dT) = L / (b^2 R_col),
// with a_p = sqrt(2 (R/2) delta), a_w = sqrt(2 R delta_w) (geometric; a^2 halved for Hertz).
// Inside, away from the walls, kappa = 4 k_p h / b^2 = 2 sqrt(2) k_p / b, against k_p / b for the
// simple cubic lattice of the same spheres and overlaps: the ratio 2 sqrt(2) is the fabric-tensor
// weighting sum_c n_z^2 = 8 cos^2(45) = 4 contacts per sphere over a volume per sphere b^3/sqrt(2).
// Counting the 8 tilted contacts as axial would give 4 * sqrt(2); using b as the layer spacing, 4.
#include "ThermalBeds.hpp"
#include "tdem/solver/HeatSteady.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace tdem {
namespace {

constexpr double kFccRadius = 0.002;
constexpr double kFccPairOverlap = 4e-6;
constexpr double kFccWallOverlap = 1.5e-6;
constexpr double kFccKappa = 205.0;
constexpr double kFccBottomTemperature = 500.0;
constexpr double kFccTopTemperature = 400.0;
constexpr double kFccSpacing = 2.0 * kFccRadius - kFccPairOverlap; // b
const double kFccLayerSpacing = kFccSpacing / std::numbers::sqrt2; // h = a/2

struct FccLattice {
    test::Bed bed;
    std::vector<std::size_t> layer_start; // first particle of each layer
    double height = 0.0;                  // L, wall to wall
    double area = 0.0;                    // (n-1)^2 b^2, or n^2 b^2 for the cubic one
    double layer_spacing = 0.0;
};

void fccAddWalls(FccLattice& out, double height, const std::string& law, ContactRadiusModel model) {
    test::Bed& bed = out.bed;
    out.height = height;
    bed.walls.walls.push_back({"bottom", test::plane(0.0, 1.0), 0, {}});
    bed.walls.walls.push_back({"plate", test::plane(height, -1.0), 0, {}});
    bed.conditions = {WallThermalCondition::fixed(kFccBottomTemperature),
                      WallThermalCondition::fixed(kFccTopTemperature)};
    bed.build({parseConductanceLaw(law), model});
}

// n: sites per side of the A layers; nz odd (B layers at both walls).
FccLattice fccLattice(int n, int nz, const std::string& law, ContactRadiusModel model) {
    FccLattice out;
    out.bed.materials = {test::material(kFccKappa, 900.0)};
    const double b = kFccSpacing;
    for (int k = 0; k < nz; ++k) {
        out.layer_start.push_back(out.bed.particles.size());
        const double z = kFccRadius - kFccWallOverlap + k * kFccLayerSpacing;
        const bool b_layer = k % 2 == 0;
        const int side = b_layer ? n - 1 : n;
        const double shift = b_layer ? 0.5 * b : 0.0;
        for (int q = 0; q < side; ++q) {
            for (int p = 0; p < side; ++p) {
                out.bed.particles.add({shift + p * b, shift + q * b, z}, kFccRadius, 0, 450.0);
            }
        }
    }
    out.layer_start.push_back(out.bed.particles.size());
    out.area = (n - 1) * (n - 1) * b * b;
    out.layer_spacing = kFccLayerSpacing;
    fccAddWalls(out, 2.0 * (kFccRadius - kFccWallOverlap) + (nz - 1) * kFccLayerSpacing, law,
                model);
    return out;
}

// The simple cubic lattice of the same spheres and overlaps (n x n columns), for the ratio.
FccLattice fccCubicLattice(int n, int nz, const std::string& law, ContactRadiusModel model) {
    FccLattice out;
    out.bed.materials = {test::material(kFccKappa, 900.0)};
    const double b = kFccSpacing;
    for (int k = 0; k < nz; ++k) {
        out.layer_start.push_back(out.bed.particles.size());
        for (int q = 0; q < n; ++q) {
            for (int p = 0; p < n; ++p) {
                out.bed.particles.add({p * b, q * b, kFccRadius - kFccWallOverlap + k * b},
                                      kFccRadius, 0, 450.0);
            }
        }
    }
    out.layer_start.push_back(out.bed.particles.size());
    out.area = n * n * b * b;
    out.layer_spacing = b;
    fccAddWalls(out, 2.0 * (kFccRadius - kFccWallOverlap) + (nz - 1) * b, law, model);
    return out;
}

double fccContactRadiusFactor(ContactRadiusModel model) {
    return model == ContactRadiusModel::geometric ? 2.0 : 1.0;
}

double fccExactKappaEff(int nz, const std::string& law, ContactRadiusModel model) {
    const double f = fccContactRadiusFactor(model);
    const double r_pair = test::referenceHalfResistance(
        law, kFccKappa, std::sqrt(f * 0.5 * kFccRadius * kFccPairOverlap));
    const double r_wall =
        test::referenceHalfResistance(law, kFccKappa, std::sqrt(f * kFccRadius * kFccWallOverlap));
    const double neighbours_above = 4.0;
    // Per wall sphere: 2 wall links r_w, (nz - 1) gaps of 4 pair contacts 2 r_p in parallel.
    const double column = 2.0 * r_wall + (nz - 1) * 2.0 * r_pair / neighbours_above;
    const double height = 2.0 * (kFccRadius - kFccWallOverlap) + (nz - 1) * kFccLayerSpacing;
    return height / (column * kFccSpacing * kFccSpacing);
}

// The conductivity inside, from the solved drop across the middle layer gap: (Q/A) h / d.
double fccInteriorKappa(const FccLattice& l, double heat_flow) {
    const auto mid = l.layer_start.size() / 2 - 1;
    const double d = l.bed.particles.temperature[l.layer_start[mid - 1]] -
                     l.bed.particles.temperature[l.layer_start[mid]];
    return heat_flow / l.area * l.layer_spacing / d;
}

TEST(FccLatticeConductivity, SteadyKappaEffIsTheExactSeriesParallelValue) {
    for (const auto& [law, model] : {std::pair{"kiani-jalali", ContactRadiusModel::geometric},
                                     std::pair{"batchelor-obrien", ContactRadiusModel::hertz}}) {
        const int n = 4;
        const int nz = 7;
        FccLattice l = fccLattice(n, nz, law, model);
        // Layers: 4 B of (n-1)^2, 3 A of n^2. Bonds: in-plane 2 s (s-1) per layer of side s,
        // 4 (n-1)^2 per layer gap; no second neighbours (distance sqrt(2) b) touch.
        const int b_layers = (nz + 1) / 2;
        const int a_layers = nz / 2;
        ASSERT_EQ(l.bed.particles.size(),
                  static_cast<std::size_t>(b_layers * (n - 1) * (n - 1) + a_layers * n * n));
        ASSERT_EQ(l.bed.graph.pairCount(),
                  static_cast<std::size_t>(b_layers * 2 * (n - 1) * (n - 2) +
                                           a_layers * 2 * n * (n - 1) +
                                           (nz - 1) * 4 * (n - 1) * (n - 1)));
        ASSERT_EQ(l.bed.graph.wallLinkCount(), static_cast<std::size_t>(2 * (n - 1) * (n - 1)));
        const SteadyState steady = solveSteadyState(l.bed.particles, l.bed.graph);
        const double dT = kFccBottomTemperature - kFccTopTemperature;
        const double kappa_eff =
            effectiveConductivity(steady.wall_heat_flow[0], l.height, l.area, dT);
        // A sparse direct solve of 84 unknowns; the overlaps come out of 2R - |x_i - x_j| with
        // ~1e-18 m round-off, 3e-13 of delta: kappa_eff agrees to ~1e-13 relative.
        EXPECT_NEAR(kappa_eff, fccExactKappaEff(nz, law, model), 1e-10 * kappa_eff) << law;
        EXPECT_NEAR(steady.wall_heat_flow[1], -steady.wall_heat_flow[0],
                    1e-10 * steady.wall_heat_flow[0]);
        // Every layer is isothermal (A layers too, whose edge spheres have fewer neighbours),
        // and the interior drops are equal.
        const double drop = l.bed.particles.temperature[l.layer_start[1]] -
                            l.bed.particles.temperature[l.layer_start[2]];
        for (int k = 0; k < nz; ++k) {
            const auto first = l.layer_start[static_cast<std::size_t>(k)];
            const auto end = l.layer_start[static_cast<std::size_t>(k) + 1];
            for (auto i = first; i < end; ++i) {
                EXPECT_NEAR(l.bed.particles.temperature[i], l.bed.particles.temperature[first],
                            1e-9);
            }
            if (k > 0 && k + 2 < nz) {
                EXPECT_NEAR(l.bed.particles.temperature[first] - l.bed.particles.temperature[end],
                            drop, 1e-9);
            }
        }
    }
}

TEST(FccLatticeConductivity, InteriorIsTwoRootTwoTimesTheSimpleCubicAtEqualPairConductance) {
    const std::string law = "kiani-jalali";
    const auto model = ContactRadiusModel::geometric;
    const int nz = 7;
    FccLattice fcc = fccLattice(4, nz, law, model);
    FccLattice cubic = fccCubicLattice(3, nz, law, model);
    const SteadyState fcc_steady = solveSteadyState(fcc.bed.particles, fcc.bed.graph);
    const SteadyState cubic_steady = solveSteadyState(cubic.bed.particles, cubic.bed.graph);
    const double fcc_kappa = fccInteriorKappa(fcc, fcc_steady.wall_heat_flow[0]);
    const double cubic_kappa = fccInteriorKappa(cubic, cubic_steady.wall_heat_flow[0]);
    // The same k_p in both: kappa_sc = k_p / b, kappa_fcc = 4 k_p h / b^2 = 2 sqrt(2) k_p / b.
    const double k_pair =
        1.0 / (2.0 * test::referenceHalfResistance(law, kFccKappa,
                                                   std::sqrt(kFccRadius * kFccPairOverlap)));
    EXPECT_NEAR(cubic_kappa, k_pair / kFccSpacing, 1e-10 * cubic_kappa);
    // Round-off only (both drops ~10 K, temperatures to ~1e-13 K).
    EXPECT_NEAR(fcc_kappa / cubic_kappa, 2.0 * std::numbers::sqrt2, 1e-10);
}

} // namespace
} // namespace tdem
