// Heat in through the walls plus heat from the sources equals the change in stored heat, to
// round-off, for every integrator on a random bed with two materials, an adiabatic side wall,
// heat sources and sinks, also with helium in the gaps; and the steady network balances its wall
// flows against the sources.
#include "ThermalBeds.hpp"
#include "tdem/solver/HeatBalance.hpp"
#include "tdem/solver/HeatSolver.hpp"
#include "tdem/solver/HeatStability.hpp"
#include "tdem/solver/HeatSteady.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace tdem {
namespace {

test::Bed bedWithSources(const ConductanceSettings& conductance = {}) {
    test::Bed bed = test::randomBed(6, 5, 7, 42);
    for (std::size_t p = 0; p < bed.particles.size(); ++p) {
        bed.particles.heat_source[p] = p % 7 == 0 ? 0.02 : (p % 11 == 0 ? -0.015 : 0.0);
    }
    bed.build(conductance);
    return bed;
}

TEST(EnergyBalance, BedHasTheContactsTheTestNeeds) {
    const test::Bed bed = bedWithSources();
    // Contacts with each wall exist, and the adiabatic side's contacts are left out of the graph.
    std::size_t side_contacts = 0;
    for (const std::uint16_t w : bed.wall_contacts.wall) {
        side_contacts += w == 1;
    }
    EXPECT_GT(side_contacts, 0u);
    EXPECT_EQ(bed.graph.wallLinkCount(), bed.wall_contacts.size() - side_contacts);
    EXPECT_GT(bed.graph.pairCount(), 2 * bed.particles.size());
}

void checkBalance(HeatMethod method, double dt_over_bound, int steps,
                  const ConductanceSettings& conductance = {}) {
    test::Bed bed = bedWithSources(conductance);
    const double initial = storedHeat(bed.particles);
    HeatSettings settings;
    settings.method = method;
    HeatSolver solver(settings);
    const double dt = dt_over_bound * explicitStableTimeStep(bed.graph, bed.particles);
    for (int s = 0; s < steps; ++s) {
        solver.step(bed.particles, bed.graph, dt);
    }
    EXPECT_GT(solver.balance().source_heat_in, 0.0);
    const double change = storedHeat(bed.particles) - initial;
    const HeatBalance& books = solver.balance();
    ASSERT_EQ(books.wall_heat_in.size(), 3u);
    EXPECT_EQ(books.wall_heat_in[1], 0.0); // adiabatic side
    EXPECT_GT(books.wall_heat_in[0], 0.0); // the hot bottom heats the bed
    EXPECT_LT(books.wall_heat_in[2], 0.0); // the cold plate cools it
    EXPECT_NEAR(books.time, steps * dt, 1e-12 * steps * dt);
    // Round-off: sum C T is ~1e4 J, so each storedHeat() is exact to ~1e-16 * 1e4 * sqrt(N);
    // the books add `steps` terms. 1e-12 of the gross heat moved is a few hundred ulps.
    const double gross = std::abs(books.wall_heat_in[0]) + std::abs(books.wall_heat_in[2]) +
                         std::abs(books.source_heat_in);
    EXPECT_NEAR(change, books.totalHeatIn(), 1e-12 * gross) << heatMethodName(method);
    // Not trivially 0 = 0: heat moved through both walls and the bed's heat content changed by
    // far more than the tolerance (the hot bottom's inflow and the cold plate's outflow nearly
    // cancel here, so the net change is a few J against a few kJ moved).
    EXPECT_GT(books.wall_heat_in[0], 100.0);
    EXPECT_GT(std::abs(change), 1e6 * 1e-12 * gross);
}

TEST(EnergyBalance, ExplicitClosesToRoundOff) {
    checkBalance(HeatMethod::explicit_euler, 0.9, 400);
}

TEST(EnergyBalance, BackwardEulerClosesToRoundOff) {
    checkBalance(HeatMethod::backward_euler, 40.0, 60);
}

TEST(EnergyBalance, CrankNicolsonClosesToRoundOff) {
    checkBalance(HeatMethod::crank_nicolson, 40.0, 60);
}

TEST(EnergyBalance, GasGapConductionClosesToRoundOff) {
    ConductanceSettings helium; // docs/models.md, "Gas-gap conduction"
    helium.gas = *namedGas("helium");
    checkBalance(HeatMethod::explicit_euler, 0.9, 300, helium);
    checkBalance(HeatMethod::backward_euler, 40.0, 40, helium);
}

TEST(EnergyBalance, RadiationWithGasClosesToRoundOff) {
    ConductanceSettings hot; // docs/models.md, "Radiation": linearised at 1000 K
    hot.gas = *namedGas("helium");
    hot.radiation = RadiationExchange{1000.0, 0.6};
    checkBalance(HeatMethod::explicit_euler, 0.9, 300, hot);
    checkBalance(HeatMethod::crank_nicolson, 40.0, 40, hot);
}

TEST(EnergyBalance, SteadyWallFlowsBalanceTheSources) {
    test::Bed bed = bedWithSources();
    const SteadyState steady = solveSteadyState(bed.particles, bed.graph);
    double wall_total = 0.0;
    double gross = 0.0;
    for (const double q : steady.wall_heat_flow) {
        wall_total += q;
        gross += std::abs(q);
    }
    EXPECT_NEAR(wall_total + steady.source_heat_flow, 0.0, 1e-10 * gross);
    EXPECT_GT(gross, 1.0);
}

} // namespace
} // namespace tdem
