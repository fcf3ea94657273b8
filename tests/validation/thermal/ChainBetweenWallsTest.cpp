// A vertical chain of spheres (alternating radii and materials) between an isothermal bottom wall
// and an isothermal top plate: a series circuit. The steady temperatures follow from the series
// resistances; the transient is the exact solution of the lumped linear system C dT/dt = -K T + b,
// written here with Eigen's symmetric eigen-decomposition of C^-1/2 K C^-1/2.
#include "ThermalBeds.hpp"
#include "tdem/solver/HeatSolver.hpp"
#include "tdem/solver/HeatSteady.hpp"

// GCC 12 with -march=native reports a false (maybe-)uninitialized warning inside Eigen's AVX-512
// dense kernels (used by the eigen-solver); this file only, the library does not use dense Eigen.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <Eigen/Dense>
#include <cmath>
#include <gtest/gtest.h>

namespace tdem {
namespace {

constexpr int chain_length = 9;
constexpr double chain_pair_overlap = 3e-6;
constexpr double chain_wall_overlap = 1e-6;
constexpr double chain_bottom_temperature = 500.0;
constexpr double chain_top_temperature = 400.0;
constexpr double initial_temperature = 300.0;
const double radii[2] = {0.002, 0.0012};
const double conductivities[2] = {205.0, 16.0};

test::Bed chain() {
    test::Bed bed;
    bed.materials = {test::material(conductivities[0], 900.0),
                     test::material(conductivities[1], 500.0, 8000.0)};
    double z = radii[0] - chain_wall_overlap;
    for (int k = 0; k < chain_length; ++k) {
        const double r = radii[k % 2];
        if (k > 0) {
            z += radii[(k - 1) % 2] + r - chain_pair_overlap;
        }
        bed.particles.add({0.0, 0.0, z}, r, static_cast<std::uint16_t>(k % 2), initial_temperature);
    }
    const double top = z + radii[(chain_length - 1) % 2] - chain_wall_overlap;
    bed.walls.walls.push_back({"bottom", test::plane(0.0, 1.0), 0, {}});
    bed.walls.walls.push_back({"top", test::plane(top, -1.0), 0, {}});
    bed.conditions = {WallThermalCondition::fixed(chain_bottom_temperature),
                      WallThermalCondition::fixed(chain_top_temperature)};
    bed.build();
    return bed;
}

// The series resistances, bottom wall first, from the formulas of docs/models.md, "Conductance
// laws" and "Contact radius" (kiani-jalali, geometric).
std::vector<double> seriesResistances() {
    std::vector<double> resistance;
    const auto r = [](int k, double a) {
        return test::referenceHalfResistance("kiani-jalali", conductivities[k % 2], a);
    };
    resistance.push_back(r(0, std::sqrt(2.0 * radii[0] * chain_wall_overlap)));
    for (int k = 0; k + 1 < chain_length; ++k) {
        const double r1 = radii[k % 2];
        const double r2 = radii[(k + 1) % 2];
        const double a = std::sqrt(2.0 * r1 * r2 / (r1 + r2) * chain_pair_overlap);
        resistance.push_back(r(k, a) + r(k + 1, a));
    }
    const int last = chain_length - 1;
    resistance.push_back(r(last, std::sqrt(2.0 * radii[last % 2] * chain_wall_overlap)));
    return resistance;
}

TEST(ChainBetweenWalls, SteadyStateIsTheSeriesCircuit) {
    test::Bed bed = chain();
    ASSERT_EQ(bed.graph.pairCount(), static_cast<std::size_t>(chain_length - 1));
    ASSERT_EQ(bed.graph.wallLinkCount(), 2u);
    const std::vector<double> resistance = seriesResistances();
    double total = 0.0;
    for (const double r : resistance) {
        total += r;
    }
    const double q = (chain_bottom_temperature - chain_top_temperature) / total;

    const SteadyState steady = solveSteadyState(bed.particles, bed.graph);
    EXPECT_EQ(steady.floating_particles, 0u);
    // Direct solve of a 9x9 SPD system: errors are ~1e-16 relative to the 500 K scale.
    double expected = chain_bottom_temperature;
    for (int k = 0; k < chain_length; ++k) {
        expected -= q * resistance[k];
        EXPECT_NEAR(bed.particles.temperature[k], expected, 1e-10) << k;
        EXPECT_NEAR(bed.particles.heat_flow[k], 0.0, 1e-12 * q) << k;
    }
    EXPECT_NEAR(steady.wall_heat_flow[0], q, 1e-10 * q);
    EXPECT_NEAR(steady.wall_heat_flow[1], -q, 1e-10 * q);
}

TEST(ChainBetweenWalls, TransientMatchesTheExactLumpedSolution) {
    // K and b of C dT/dt = -K T + b, from the series resistances.
    const std::vector<double> resistance = seriesResistances();
    Eigen::MatrixXd stiffness = Eigen::MatrixXd::Zero(chain_length, chain_length);
    Eigen::VectorXd source = Eigen::VectorXd::Zero(chain_length);
    stiffness(0, 0) += 1.0 / resistance[0];
    source[0] += chain_bottom_temperature / resistance[0];
    for (int k = 0; k + 1 < chain_length; ++k) {
        const double g = 1.0 / resistance[k + 1];
        stiffness(k, k) += g;
        stiffness(k + 1, k + 1) += g;
        stiffness(k, k + 1) -= g;
        stiffness(k + 1, k) -= g;
    }
    stiffness(chain_length - 1, chain_length - 1) += 1.0 / resistance[chain_length];
    source[chain_length - 1] += chain_top_temperature / resistance[chain_length];

    Eigen::VectorXd capacity(chain_length);
    for (int k = 0; k < chain_length; ++k) {
        capacity[k] = 4.0 / 3.0 * std::numbers::pi * std::pow(radii[k % 2], 3) *
                      (k % 2 == 0 ? 2500.0 * 900.0 : 8000.0 * 500.0);
    }
    // Matrix-vector products are written as loops: GCC 12 -march=native flags a false
    // maybe-uninitialized inside Eigen's vectorised dense GEMV.
    const auto multiply = [](const Eigen::MatrixXd& m, const Eigen::VectorXd& v, bool transpose) {
        Eigen::VectorXd out = Eigen::VectorXd::Zero(v.size());
        for (Eigen::Index r = 0; r < m.rows(); ++r) {
            for (Eigen::Index c = 0; c < m.cols(); ++c) {
                out[r] += (transpose ? m(c, r) : m(r, c)) * v[c];
            }
        }
        return out;
    };
    const Eigen::VectorXd s = capacity.cwiseSqrt();
    Eigen::MatrixXd symmetric = stiffness;
    for (int r = 0; r < chain_length; ++r) {
        for (int c = 0; c < chain_length; ++c) {
            symmetric(r, c) /= s[r] * s[c];
        }
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(symmetric);
    const Eigen::MatrixXd& vectors = eigen.eigenvectors();
    const Eigen::VectorXd& rates = eigen.eigenvalues();
    // Steady state: T_ss = C^-1/2 V L^-1 V^T C^-1/2 b; mode amplitudes V^T C^1/2 (T0 - T_ss).
    const Eigen::VectorXd steady = s.cwiseInverse().cwiseProduct(multiply(
        vectors,
        multiply(vectors, s.cwiseInverse().cwiseProduct(source), true).cwiseQuotient(rates),
        false));
    const Eigen::VectorXd initial = Eigen::VectorXd::Constant(chain_length, initial_temperature);
    const Eigen::VectorXd modes0 = multiply(vectors, s.cwiseProduct(initial - steady), true);
    const auto exact = [&](double t) -> Eigen::VectorXd {
        const Eigen::VectorXd decay = (-rates.array() * t).exp().matrix();
        return steady +
               s.cwiseInverse().cwiseProduct(multiply(vectors, decay.cwiseProduct(modes0), false));
    };
    const double fastest = rates.maxCoeff();
    const double slowest = rates.minCoeff();

    // CN with dt = 1 / (20 fastest rate), read at two slow time constants. Its error per mode is
    // about (rate dt)^2 / 12 * rate t e^{-rate t} * amplitude <= 2e-4 / e * 200 K ~ 0.02 K for the
    // fast modes and far less for the slow ones; we then demand the 4x drop of second order.
    const double t_end = 2.0 / slowest;
    const auto run = [&](HeatMethod method, double dt) {
        test::Bed bed = chain();
        HeatSettings settings;
        settings.method = method;
        HeatSolver solver(settings);
        solver.advance(bed.particles, bed.graph, t_end, dt);
        const Eigen::VectorXd expected = exact(solver.balance().time);
        double worst = 0.0;
        for (int k = 0; k < chain_length; ++k) {
            EXPECT_NEAR(bed.particles.heatCapacityOf(k), capacity[k], 1e-14 * capacity[k]);
            worst = std::max(worst, std::abs(bed.particles.temperature[k] - expected[k]));
        }
        return worst;
    };
    const double dt = 1.0 / (20.0 * fastest);
    const double cn = run(HeatMethod::crank_nicolson, dt);
    const double cn_half = run(HeatMethod::crank_nicolson, 0.5 * dt);
    EXPECT_LT(cn, 0.02);
    EXPECT_NEAR(cn / cn_half, 4.0, 0.2);
    const double be = run(HeatMethod::backward_euler, dt);
    const double be_half = run(HeatMethod::backward_euler, 0.5 * dt);
    EXPECT_NEAR(be / be_half, 2.0, 0.1);
    // Explicit at a quarter of its bound: first order as well.
    const double bound = [&] {
        double b = 1e300;
        for (int k = 0; k < chain_length; ++k) {
            b = std::min(b, capacity[k] / stiffness(k, k));
        }
        return b;
    }();
    const double ex = run(HeatMethod::explicit_euler, 0.25 * bound);
    const double ex_half = run(HeatMethod::explicit_euler, 0.125 * bound);
    EXPECT_NEAR(ex / ex_half, 2.0, 0.1);
}

} // namespace
} // namespace tdem
