// Coupled heat with a [gas]: the DEM's list reaches the gas lens, and the fused contact pass (and
// the implicit path's networks) conduct across gaps as the static heat stage does. Checked
// against the static stage's own path: findContacts with the gas's reach, ConductanceGraph and the
// steady solve, on the bed as the coupled run left it.

#include "tdem/io/CaseFile.hpp"
#include "tdem/neighbor/ContactSearch.hpp"
#include "tdem/solver/DemSolver.hpp"
#include "tdem/solver/HeatBalance.hpp"
#include "tdem/solver/HeatSteady.hpp"
#include "tdem/workflow/CoupledHeat.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <omp.h>
#include <string>

namespace tdem {
namespace {

constexpr double kGasCoupledRadius = 0.001;
constexpr double kGasCoupledOverlap = 2e-7;
constexpr double kGasCoupledBottom = 400.0;
constexpr double kGasCoupledTop = 300.0;

CaseConfig gasCoupledConfig(const std::string& solver) {
    return parseCaseString(R"([material]
youngs_modulus = 1.0e9
conductivity = 1.0
[container]
radius = 0.01
height = 0.1
[particles]
count = 6
[heat]
coupled = true
solver = ")" + solver + R"("
every_n_steps = 1
bottom_temperature = 400.0
top_temperature = 300.0
initial_temperature = 350.0
[gas]
name = "air"
)");
}

/// Two columns of three spheres between the floor and the plate: the first a touching chain of
/// radius R (solid contacts with the gas lens around them, floor and plate touching), the second
/// of radius 0.96 R beside it 0.05 R clear, 0.03 R above the floor, 0.04 R below the plate and its
/// spheres equally far apart (0.085 R less the overlaps: gas only). Nothing moves but the
/// chain's spheres, by an ulp of their overlaps (no gravity).
struct GasCoupledBed {
    Particles particles;
    Walls walls;
    double plate_z = 0.0;

    GasCoupledBed() {
        const double r = kGasCoupledRadius;
        const double pitch = 2.0 * r - kGasCoupledOverlap;
        for (int k = 0; k < 3; ++k) {
            particles.add({0.0, 0.0, r - kGasCoupledOverlap + k * pitch}, r, 0, 350.0);
        }
        plate_z = r - kGasCoupledOverlap + 2.0 * pitch + r - kGasCoupledOverlap;
        const double rf = 0.96 * r;
        const double bottom = 0.03 * r + rf;
        const double free_pitch = (plate_z - 0.04 * r - rf - bottom) / 2.0;
        for (int k = 0; k < 3; ++k) {
            particles.add({r + rf + 0.05 * r, 0.0, bottom + k * free_pitch}, rf, 0, 350.0);
        }
        walls = cylinderContainer(0.01, plate_z, 1);
    }
};

/// Heat capacity small enough that the explicit step relaxes the bed to steady state in a few
/// thousand DEM steps (the DEM does not see it).
Material gasCoupledMaterial(const CaseConfig& config) {
    Material m = config.material;
    m.heat_capacity = 2e-3;
    return m;
}

DemSettings gasCoupledSettings(const Material& m) {
    DemSettings s{{0.0, 0.0, 0.0}, 0.2 * rayleighTime(m, kGasCoupledRadius), 0.0};
    s.parallel_threshold = 1; // the parallel pass, even for six spheres
    s.block_size = 2;         // cross entries between blocks
    return s;
}

/// The static stage's steady heat flow into the bed at the bottom wall, for the bed as it is.
double staticSteadyFlow(const Particles& bed, const Walls& walls, const Material& m) {
    const CaseConfig config = gasCoupledConfig("explicit");
    PairContacts pairs;
    WallContacts wall_contacts;
    findContacts(bed, walls, pairs, wall_contacts, config.gas->properties.cutoff);
    std::vector<WallThermalCondition> conditions(walls.size(), WallThermalCondition::adiabatic());
    conditions[*walls.find("bottom")] = WallThermalCondition::fixed(kGasCoupledBottom);
    conditions[*walls.find("plate")] = WallThermalCondition::fixed(kGasCoupledTop);
    ConductanceSettings settings;
    settings.gas = config.gas->properties;
    ConductanceGraph graph;
    const std::vector<Material> materials{m, m};
    graph.build(bed, materials, pairs, wall_contacts, conditions, settings);
    Particles copy = bed;
    return solveSteadyState(copy, graph).wall_heat_flow[*walls.find("bottom")];
}

struct GasCoupledRun {
    Particles particles;
    Walls walls;
    double heat_flow_bottom = 0.0;
    double heat_flow_top = 0.0;
    double stored_change = 0.0;
    double wall_heat_in = 0.0;
};

GasCoupledRun runGasCoupled(const std::string& solver_kind, int threads, std::uint64_t steps) {
    const CaseConfig config = gasCoupledConfig(solver_kind);
    const Material m = gasCoupledMaterial(config);
    GasCoupledBed bed;
    const int threads_before = omp_get_max_threads();
    omp_set_num_threads(threads);
    DemSolver solver(bed.particles, bed.walls, {m, m}, gasCoupledSettings(m));
    CoupledHeat heat(config, solver);
    solver.setAfterStep([&] { heat.afterStep(); });
    const double stored_start = storedHeat(bed.particles);
    solver.run(steps);
    omp_set_num_threads(threads_before);
    const HeatBalance& b = heat.balance();
    return {bed.particles,
            bed.walls,
            b.wall_heat_flow[*bed.walls.find("bottom")],
            b.wall_heat_flow[*bed.walls.find("plate")],
            storedHeat(bed.particles) - stored_start,
            b.wallHeatIn()};
}

TEST(CoupledGasHeat, TheListReachesTheLensOnlyWithAGas) {
    const CaseConfig config = gasCoupledConfig("explicit");
    const Material m = gasCoupledMaterial(config);
    GasCoupledBed bed;
    DemSolver solver(bed.particles, bed.walls, {m, m}, gasCoupledSettings(m));
    const std::size_t vacuum_entries = solver.neighbors().pairEntries();
    EXPECT_EQ(solver.listReach(), 0.0);
    CoupledHeat heat(config, solver);
    solver.setAfterStep([&] { heat.afterStep(); });
    solver.run(1);
    // The largest sphere's cutoff.
    EXPECT_EQ(solver.listReach(), config.gas->properties.cutoff * kGasCoupledRadius);
    EXPECT_EQ(solver.neighbors().reach(), solver.listReach());
    // In vacuum the chain's 2 touching pairs; with the lens also the free column's 2 pairs
    // (0.08 R apart) and the 3 side by side (0.05 R).
    EXPECT_EQ(vacuum_entries, 2u);
    EXPECT_GE(solver.neighbors().pairEntries(), 7u);
}

TEST(CoupledGasHeat, ExplicitSteadyFlowMatchesTheStaticStagesSolve) {
    // dt sum_j k_ij / C_i is ~0.1 here: 40 000 steps leave the transient far below round-off.
    const GasCoupledRun run = runGasCoupled("explicit", 1, 40000);
    const double expected = staticSteadyFlow(run.particles, run.walls,
                                             gasCoupledMaterial(gasCoupledConfig("explicit")));
    ASSERT_GT(expected, 0.0);
    // Both paths compute the same conductances (the contact radius to an ulp or two: the fused
    // pass takes it from the force's square root); the transient has died out to round-off
    // (measured: 5e-15 apart).
    EXPECT_NEAR(run.heat_flow_bottom / expected, 1.0, 1e-12);
    EXPECT_NEAR(-run.heat_flow_top / expected, 1.0, 1e-12);
    // The books close: the heat in through the walls is the heat stored, to round-off.
    EXPECT_NEAR(run.stored_change, run.wall_heat_in, 1e-12 * std::abs(run.wall_heat_in) + 1e-18);
}

TEST(CoupledGasHeat, ImplicitSteadyFlowMatchesTheStaticStagesSolve) {
    // Backward Euler at dt = 0.2 t_R: the same relaxation, the networks built each step from
    // the list's pairs within the cutoff (DemSolver::contacts with the gas reach).
    const GasCoupledRun run = runGasCoupled("implicit", 1, 40000);
    const double expected = staticSteadyFlow(run.particles, run.walls,
                                             gasCoupledMaterial(gasCoupledConfig("explicit")));
    EXPECT_NEAR(run.heat_flow_bottom / expected, 1.0, 1e-12);
    EXPECT_NEAR(-run.heat_flow_top / expected, 1.0, 1e-12);
}

TEST(CoupledGasHeat, OneAndTwoThreadsGiveTheSameBits) {
    const GasCoupledRun one = runGasCoupled("explicit", 1, 3000);
    const GasCoupledRun two = runGasCoupled("explicit", 2, 3000);
    for (std::size_t i = 0; i < one.particles.size(); ++i) {
        EXPECT_EQ(one.particles.temperature[i], two.particles.temperature[i]) << "sphere " << i;
        EXPECT_EQ(one.particles.position[i].z, two.particles.position[i].z) << "sphere " << i;
    }
    EXPECT_EQ(one.heat_flow_bottom, two.heat_flow_bottom);
}

} // namespace
} // namespace tdem
