// A simple cubic lattice of equal spheres, uniform overlap, between an isothermal bottom wall and
// top plate. By symmetry every layer is isothermal, the lateral contacts carry nothing, and each
// column is a series circuit: wall contact, nz - 1 pair contacts, wall contact. So
//     R_col = 2 r(a_w) + (nz - 1) 2 r(a_p),   Q = n_col dT / R_col,   A = n_col s^2,
//     kappa_eff = Q L / (A dT) = L / (R_col s^2),   L = 2 (R - delta_w) + (nz - 1) s,
// with s = 2R - delta the spacing, a_p = sqrt(2 (R/2) delta), a_w = sqrt(2 R delta_w). For a tall
// column the wall layers stop mattering and kappa_eff -> k_p / s ~ k_p / (2R), k_p = 1/(2 r(a_p)).
#include "ThermalBeds.hpp"
#include "tdem/solver/HeatSteady.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace tdem {
namespace {

constexpr double kCubicRadius = 0.002;
constexpr double kCubicPairOverlap = 4e-6;
constexpr double kCubicWallOverlap = 1.5e-6;
constexpr double kCubicKappa = 205.0;
constexpr double kCubicBottomTemperature = 500.0;
constexpr double kCubicTopTemperature = 400.0;

struct Lattice {
    test::Bed bed;
    double height = 0.0; // L, wall to wall
    double area = 0.0;   // n_col s^2
};

Lattice lattice(int nx, int ny, int nz, const std::string& law, ContactRadiusModel model) {
    Lattice out;
    test::Bed& bed = out.bed;
    bed.materials = {test::material(kCubicKappa, 900.0)};
    const double s = 2.0 * kCubicRadius - kCubicPairOverlap;
    for (int k = 0; k < nz; ++k) {
        for (int j = 0; j < ny; ++j) {
            for (int i = 0; i < nx; ++i) {
                bed.particles.add({i * s, j * s, kCubicRadius - kCubicWallOverlap + k * s},
                                  kCubicRadius, 0, 450.0);
            }
        }
    }
    out.height = 2.0 * (kCubicRadius - kCubicWallOverlap) + (nz - 1) * s;
    out.area = nx * ny * s * s;
    bed.walls.walls.push_back({"bottom", test::plane(0.0, 1.0), 0, {}});
    bed.walls.walls.push_back({"plate", test::plane(out.height, -1.0), 0, {}});
    bed.conditions = {WallThermalCondition::fixed(kCubicBottomTemperature),
                      WallThermalCondition::fixed(kCubicTopTemperature)};
    bed.build({parseConductanceLaw(law), model});
    return out;
}

double exactKappaEff(int nz, const std::string& law, ContactRadiusModel model) {
    const double f = model == ContactRadiusModel::geometric ? 2.0 : 1.0;
    const double a_pair = std::sqrt(f * 0.5 * kCubicRadius * kCubicPairOverlap);
    const double a_wall = std::sqrt(f * kCubicRadius * kCubicWallOverlap);
    const double column = 2.0 * test::referenceHalfResistance(law, kCubicKappa, a_wall) +
                          (nz - 1) * 2.0 * test::referenceHalfResistance(law, kCubicKappa, a_pair);
    const double s = 2.0 * kCubicRadius - kCubicPairOverlap;
    const double height = 2.0 * (kCubicRadius - kCubicWallOverlap) + (nz - 1) * s;
    return height / (column * s * s);
}

TEST(CubicLatticeConductivity, SteadyKappaEffIsTheExactLatticeValue) {
    for (const auto& [law, model] : {std::pair{"kiani-jalali", ContactRadiusModel::geometric},
                                     std::pair{"batchelor-obrien", ContactRadiusModel::hertz}}) {
        const int nx = 4;
        const int ny = 3;
        const int nz = 6;
        Lattice l = lattice(nx, ny, nz, law, model);
        // Every lateral neighbour touches too: x-bonds (nx-1) ny nz, y-bonds nx (ny-1) nz,
        // z-bonds nx ny (nz-1).
        ASSERT_EQ(
            l.bed.graph.pairCount(),
            static_cast<std::size_t>((nx - 1) * ny * nz + nx * (ny - 1) * nz + nx * ny * (nz - 1)));
        ASSERT_EQ(l.bed.graph.wallLinkCount(), static_cast<std::size_t>(2 * nx * ny));
        const SteadyState steady = solveSteadyState(l.bed.particles, l.bed.graph);
        const double dT = kCubicBottomTemperature - kCubicTopTemperature;
        const double kappa_eff =
            effectiveConductivity(steady.wall_heat_flow[0], l.height, l.area, dT);
        // A sparse direct solve of 72 unknowns: round-off ~1e-14 relative.
        EXPECT_NEAR(kappa_eff, exactKappaEff(nz, law, model), 1e-10 * kappa_eff) << law;
        EXPECT_NEAR(steady.wall_heat_flow[1], -steady.wall_heat_flow[0],
                    1e-10 * steady.wall_heat_flow[0]);
        // Layers are isothermal: the lateral bonds carry nothing.
        for (int k = 0; k < nz; ++k) {
            const double layer = l.bed.particles.temperature[static_cast<std::size_t>(k * nx * ny)];
            for (int m = 0; m < nx * ny; ++m) {
                EXPECT_NEAR(l.bed.particles.temperature[static_cast<std::size_t>(k * nx * ny + m)],
                            layer, 1e-9);
            }
        }
    }
}

TEST(CubicLatticeConductivity, TallColumnApproachesPairConductanceOverDiameter) {
    const std::string law = "kiani-jalali";
    const double a_pair = std::sqrt(kCubicRadius * kCubicPairOverlap);
    const double k_pair = 1.0 / (2.0 * test::referenceHalfResistance(law, kCubicKappa, a_pair));
    const double limit = k_pair / (2.0 * kCubicRadius);
    double previous_gap = 1.0;
    for (const int nz : {5, 50, 500}) {
        Lattice l = lattice(1, 1, nz, law, ContactRadiusModel::geometric);
        const SteadyState steady = solveSteadyState(l.bed.particles, l.bed.graph);
        const double kappa_eff =
            effectiveConductivity(steady.wall_heat_flow[0], l.height, l.area,
                                  kCubicBottomTemperature - kCubicTopTemperature);
        EXPECT_NEAR(kappa_eff, exactKappaEff(nz, law, ContactRadiusModel::geometric),
                    1e-9 * kappa_eff);
        const double gap = std::abs(kappa_eff / limit - 1.0);
        EXPECT_LT(gap, previous_gap);
        previous_gap = gap;
    }
    // At nz = 500: the wall layers (r_w = 1.155 r_p here) shift kappa_eff by ~0.155 / 500 = 3e-4
    // and the spacing 2R - delta by delta / 2R = 1e-3, so the gap is ~7e-4 < 5e-3.
    EXPECT_LT(previous_gap, 5e-3);
}

} // namespace
} // namespace tdem
