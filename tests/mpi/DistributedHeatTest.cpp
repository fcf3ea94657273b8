// The static heat network over the ranks (parallel/DistributedHeat) against the serial solvers
// on the whole bed (solveSteadyState, HeatSolver) and against the exact series sum of a lattice
// (docs/reliability.md, "Heat under MPI").

#include "tdem/parallel/DistributedHeat.hpp"

#include "Distributed.hpp"
#include "tdem/analysis/AffineConductivity.hpp"
#include "tdem/analysis/BulkRegion.hpp"
#include "tdem/analysis/ContactStatistics.hpp"
#include "tdem/analysis/HeightBinning.hpp"
#include "tdem/geometry/Wall.hpp"
#include "tdem/neighbor/ContactSearch.hpp"
#include "tdem/solver/HeatSolver.hpp"
#include "tdem/solver/HeatStability.hpp"
#include "tdem/solver/HeatSteady.hpp"
#include "tdem/workflow/Bed.hpp"
#include "tdem/workflow/HeatShare.hpp"
#include "tdem/workflow/HeatStage.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

// The distributed solves need hypre, in the MPI build only.
#ifdef TDEM_MPI

namespace tdem::test {
namespace {

constexpr double kHeatLatticeRadius = 0.001;
constexpr double kHeatBottom = 500.0;
constexpr double kHeatTop = 400.0;
constexpr double kHeatInitial = 300.0;

/// The beds of these tests: spheres of radius R on a cubic lattice of spacing 1.99 R, each
/// moved by up to `jitter` R along each axis and its radius changed by up to `jitter` R (a
/// random network: every overlap, so every conductance, differs), between the floor z = 0 and a
/// plate overlapping the top layer as the floor the bottom one. Every `rattler_every`-th sphere
/// (0: none) is shrunk to R / 2: it touches nothing and floats.
struct HeatLattice {
    Particles particles;
    Walls walls;
    std::vector<Material> materials;
    std::vector<WallThermalCondition> conditions;
};

HeatLattice heatLattice(int side, int layers, double jitter, std::size_t rattler_every) {
    const double r = kHeatLatticeRadius;
    const double spacing = 1.99 * r;
    std::mt19937_64 random(19);
    std::uniform_real_distribution<double> shift(-jitter * r, jitter * r);
    HeatLattice bed;
    for (int z = 0; z < layers; ++z) {
        for (int y = 0; y < side; ++y) {
            for (int x = 0; x < side; ++x) {
                const Vec3 at{(x - 0.5 * (side - 1)) * spacing + shift(random),
                              (y - 0.5 * (side - 1)) * spacing + shift(random),
                              0.995 * r + z * spacing + shift(random)};
                const std::size_t k = bed.particles.add(at, r + shift(random), 0, kHeatInitial);
                bed.particles.id[k] = static_cast<std::uint32_t>(k);
                const bool interior = x > 0 && y > 0 && z > 0 && z + 1 < layers;
                if (rattler_every > 0 && interior && k % rattler_every == 0) {
                    bed.particles.radius[k] = 0.5 * r;
                }
            }
        }
    }
    double top = 0.0;
    for (std::size_t k = 0; k < bed.particles.size(); ++k) {
        top = std::max(top, bed.particles.position[k].z);
    }
    Material glass;
    glass.density = 2500.0;
    glass.conductivity = 1.0;
    glass.heat_capacity = 800.0;
    bed.materials = {glass, glass};
    bed.particles.setDerived(bed.materials);
    bed.walls = cylinderContainer(side * spacing, top + 0.995 * r, 1);
    bed.conditions.assign(bed.walls.size(), WallThermalCondition::adiabatic());
    bed.conditions[*bed.walls.find("bottom")] = WallThermalCondition::fixed(kHeatBottom);
    bed.conditions[*bed.walls.find("plate")] = WallThermalCondition::fixed(kHeatTop);
    return bed;
}

/// The bed with kappa(T) (a polynomial, +25 % from 300 to 500 K) and c_p(T) (a table).
HeatLattice withCurves(HeatLattice bed) {
    for (Material& m : bed.materials) {
        m.conductivity_curve.coefficients = {0.5, 1.5e-3};
        m.heat_capacity_curve.temperature = {300.0, 500.0};
        m.heat_capacity_curve.value = {700.0, 1000.0};
    }
    bed.particles.setDerived(bed.materials);
    return bed;
}

/// The whole bed's network (`reach`: findContacts', the gas cutoff).
ConductanceGraph wholeGraph(const HeatLattice& bed, const HeatSettings& settings,
                            double reach = 0.0) {
    PairContacts pairs;
    WallContacts walls;
    findContacts(bed.particles, bed.walls, pairs, walls, reach);
    ConductanceGraph graph;
    graph.build(bed.particles, bed.materials, pairs, walls, bed.conditions, settings.conductance);
    return graph;
}

/// The network from each rank's share of the bed, split with no regard to position (the heat
/// stage's shares: a DEM run's own particles, a file's rows).
DistributedHeat distributedOver(const HeatLattice& bed, const HeatSettings& settings,
                                double reach = 0.0, std::optional<DomainGrid> grid = std::nullopt) {
    return {roundRobinShare(bed.particles, Communicator()),
            bed.materials,
            bed.walls,
            bed.conditions,
            settings,
            reach,
            grid};
}

/// N x 1 x 1 slabs along x whose first plane lies left of the bed: rank 0 owns nothing.
DomainGrid gridWithAnEmptyRank(const Particles& bed, int ranks) {
    Vec3 low;
    Vec3 high;
    boundingBox(bed, low, high);
    DomainGrid grid(GridShape{{ranks, 1, 1}}, low, high);
    std::vector<double> cuts;
    for (int k = 1; k < ranks; ++k) {
        cuts.push_back(k == 1 ? low.x - 1.0 : low.x + (high.x - low.x) * (k - 1) / (ranks - 1));
    }
    grid.setCuts(0, cuts);
    return grid;
}

double largestDifference(const Particles& a, const Particles& b) {
    double largest = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        largest = std::max(largest, std::abs(a.temperature[k] - b.temperature[k]));
    }
    return largest;
}

} // namespace

// Columns of identical spheres, every layer at one height: the lateral contacts carry nothing
// (no temperature difference across them) and each column is a series of 2 wall and layers - 1
// pair conductances. The distributed steady solve gives that sum's heat flow to 1e-10: the
// solver's relative residual 1e-14 times the network's condition number (a 12-sphere chain's
// ~ 1e2) leaves ~1e-12.
TEST(DistributedHeat, SteadyLatticeGivesTheSeriesSumOfItsColumns) {
    const int side = 6;
    const int layers = 12;
    const HeatLattice bed = heatLattice(side, layers, 0.0, 0);
    const HeatSettings settings;
    const ConductanceGraph whole = wholeGraph(bed, settings);
    const double k_pair = whole.pairConductance()[0];
    const double k_wall = whole.wallLinkConductance()[0];
    const double column = (kHeatBottom - kHeatTop) / (2.0 / k_wall + (layers - 1) / k_pair);
    const double expected = side * side * column;

    DistributedHeat heat = distributedOver(bed, settings);
    Particles result = bed.particles;
    const SteadyState steady = heat.solveSteady(result);
    const std::size_t bottom = *bed.walls.find("bottom");
    const std::size_t top = *bed.walls.find("plate");
    EXPECT_NEAR(steady.wall_heat_flow[bottom], expected, 1e-10 * expected);
    EXPECT_NEAR(steady.wall_heat_flow[top], -expected, 1e-10 * expected);
    EXPECT_EQ(steady.floating_particles, 0U);
    EXPECT_GT(heat.lastSolve().iterations, 0);
    EXPECT_LE(heat.lastSolve().relative_residual, kHypreRelativeTolerance);
}

// A random network with rattlers: the distributed steady solve against Eigen's direct solve on
// the whole bed. Heat flows and so kappa_eff to 1e-10 (relative), temperatures to 1e-10 of the
// wall difference; the rattlers keep their temperature, as in the serial solve, exactly; a second
// solve gives the same bits.
TEST(DistributedHeat, SteadyRandomBedGivesTheSerialHeatFlowAndTemperatures) {
    const HeatLattice bed = heatLattice(9, 12, 0.002, 37);
    const HeatSettings settings;
    Particles serial = bed.particles;
    ConductanceGraph graph = wholeGraph(bed, settings);
    const SteadyState expected = solveSteadyState(serial, graph);
    ASSERT_GT(expected.floating_particles, 0U);

    DistributedHeat heat = distributedOver(bed, settings);
    Particles result = bed.particles;
    const SteadyState steady = heat.solveSteady(result);
    for (std::size_t w = 0; w < bed.walls.size(); ++w) {
        EXPECT_NEAR(steady.wall_heat_flow[w], expected.wall_heat_flow[w],
                    1e-10 * std::abs(expected.wall_heat_flow[0]))
            << "wall " << w;
    }
    EXPECT_EQ(steady.floating_particles, expected.floating_particles);
    EXPECT_LE(largestDifference(result, serial), 1e-10 * (kHeatBottom - kHeatTop));
    // Repeatable: a second network and solve on the same ranks give the same bits.
    DistributedHeat again = distributedOver(bed, settings);
    Particles repeated = bed.particles;
    again.solveSteady(repeated);
    EXPECT_EQ(largestDifference(repeated, result), 0.0);
    for (std::size_t k = 0; k < result.size(); ++k) {
        if (result.radius[k] < 0.75 * kHeatLatticeRadius) {
            EXPECT_EQ(result.temperature[k], kHeatInitial);
        }
    }
}

/// Steps `steps` times with dt on the whole bed (HeatSolver) and over the ranks; returns the
/// largest temperature difference and checks both sets of books (`bitwise`: equal).
double transientDifference(HeatMethod method, double dt, int steps, bool bitwise,
                           bool curves = false) {
    const HeatLattice bed =
        curves ? withCurves(heatLattice(8, 10, 0.002, 0)) : heatLattice(8, 10, 0.002, 0);
    HeatSettings settings;
    settings.method = method;
    ConductanceGraph graph = wholeGraph(bed, settings);
    Particles serial = bed.particles;
    HeatSolver solver(settings);
    DistributedHeat heat = distributedOver(bed, settings);
    Particles result = bed.particles;
    const double stored_start = storedHeat(bed.particles);
    solver.advance(serial, graph, steps * dt, dt);
    EXPECT_EQ(heat.advance(result, steps * dt, dt), static_cast<std::size_t>(steps));
    const HeatBalance books = heat.balance();
    const HeatBalance& serial_books = solver.balance();
    // The books close to round-off of the stored heat (~ N C T eps; sum C T, not the enthalpy,
    // whose origin with a c_p table is the table's first temperature).
    const double stored_change = storedHeat(result) - stored_start;
    double heat_scale = 0.0;
    for (std::size_t k = 0; k < bed.particles.localCount(); ++k) {
        heat_scale += bed.particles.heatCapacityOf(k) * bed.particles.temperature[k];
    }
    const double round_off = 64 * 1e-16 * heat_scale;
    EXPECT_NEAR(stored_change, books.totalHeatIn(), round_off);
    EXPECT_NEAR(books.wallHeatIn(), serial_books.wallHeatIn(), round_off);
    EXPECT_EQ(books.time, serial_books.time);
    for (std::size_t w = 0; w < bed.walls.size(); ++w) {
        EXPECT_NEAR(books.wall_heat_flow[w], serial_books.wall_heat_flow[w],
                    1e-10 * std::abs(serial_books.wall_heat_flow[0]));
        if (bitwise) {
            EXPECT_EQ(books.wall_heat_flow[w], serial_books.wall_heat_flow[w]);
            EXPECT_EQ(books.wall_heat_in[w], serial_books.wall_heat_in[w]);
        }
    }
    return largestDifference(result, serial);
}

// Backward Euler and Crank-Nicolson at ten times the explicit bound: each step one distributed
// solve, to 1e-14 relative residual, so the temperatures follow the direct solve's to 1e-10 of
// the wall difference.
TEST(DistributedHeat, ImplicitStepsGiveTheSerialTemperatures) {
    const HeatLattice bed = heatLattice(8, 10, 0.002, 0);
    const double bound = explicitStableTimeStep(wholeGraph(bed, HeatSettings{}), bed.particles);
    for (const HeatMethod method : {HeatMethod::backward_euler, HeatMethod::crank_nicolson}) {
        EXPECT_LE(transientDifference(method, 10.0 * bound, 6, false),
                  1e-10 * (kHeatBottom - kHeatTop))
            << heatMethodName(method);
    }
}

// Explicit steps at half the bound give the serial bits on any rank count: the conductances are
// the same formulas on the same positions, each particle's heat flow is summed over its partners
// in id order (the serial sum's order too: the whole bed's pairs are ordered by (i, j) and its
// particles by id), and the walls' flows over their links in id order.
TEST(DistributedHeat, ExplicitStepsGiveTheSerialBits) {
    const HeatLattice bed = heatLattice(8, 10, 0.002, 0);
    const double bound = explicitStableTimeStep(wholeGraph(bed, HeatSettings{}), bed.particles);
    EXPECT_EQ(transientDifference(HeatMethod::explicit_euler, 0.5 * bound, 50, true), 0.0);
}

// With kappa(T) the steady network is solved by Picard iterations on both paths (the maximum
// change over the ranks stops every rank at the same iteration): the same answer to 1e-10, as
// the constant network's.
TEST(DistributedHeat, SteadyWithTemperatureDependentPropertiesGivesTheSerialAnswer) {
    const HeatLattice bed = withCurves(heatLattice(9, 12, 0.002, 37));
    const HeatSettings settings;
    Particles serial = bed.particles;
    ConductanceGraph graph = wholeGraph(bed, settings);
    const SteadyState expected = solveSteadyState(serial, graph);
    ASSERT_GT(expected.picard_iterations, 2U);
    DistributedHeat heat = distributedOver(bed, settings);
    Particles result = bed.particles;
    const SteadyState steady = heat.solveSteady(result);
    for (std::size_t w = 0; w < bed.walls.size(); ++w) {
        EXPECT_NEAR(steady.wall_heat_flow[w], expected.wall_heat_flow[w],
                    1e-10 * std::abs(expected.wall_heat_flow[0]))
            << "wall " << w;
    }
    EXPECT_LE(largestDifference(result, serial), 1e-10 * (kHeatBottom - kHeatTop));
}

// Explicit steps with kappa(T) and c_p(T): each step's conductances at the step's temperatures
// (a pair across a cut from the same two temperatures on both ranks) and the enthalpy update,
// the serial bits on any rank count; implicit steps to the solver's tolerance.
TEST(DistributedHeat, TemperatureDependentStepsGiveTheSerialTemperatures) {
    const HeatLattice bed = withCurves(heatLattice(8, 10, 0.002, 0));
    const double bound = explicitStableTimeStep(wholeGraph(bed, HeatSettings{}), bed.particles);
    EXPECT_EQ(transientDifference(HeatMethod::explicit_euler, 0.5 * bound, 30, true, true), 0.0);
    EXPECT_LE(transientDifference(HeatMethod::backward_euler, 10.0 * bound, 4, false, true),
              1e-10 * (kHeatBottom - kHeatTop));
}

// Air in the gaps (links up to half a radius apart, conducting through the gas only where the
// spheres do not touch) and, on two or more ranks, a rank that owns no particle and no matrix
// row: the steady solve still gives the serial heat flows to 1e-10 and explicit steps the serial
// bits.
TEST(DistributedHeat, GasLinksAndAnEmptyRankKeepTheSerialResults) {
    const HeatLattice bed = heatLattice(7, 9, 0.002, 23);
    HeatSettings settings;
    settings.conductance.gas = GasGap{};
    const double reach = settings.conductance.gas->cutoff;
    const Communicator comm;
    const DomainGrid grid = gridWithAnEmptyRank(bed.particles, comm.size());
    ConductanceGraph graph = wholeGraph(bed, settings, reach);
    Particles serial = bed.particles;
    const SteadyState expected = solveSteadyState(serial, graph);

    DistributedHeat heat = distributedOver(bed, settings, reach, grid);
    if (comm.size() > 1) {
        EXPECT_EQ(heat.particles().localCount() == 0, comm.rank() == 0);
    }
    Particles result = bed.particles;
    const SteadyState steady = heat.solveSteady(result);
    EXPECT_NEAR(steady.wall_heat_flow[0], expected.wall_heat_flow[0],
                1e-10 * std::abs(expected.wall_heat_flow[0]));
    EXPECT_LE(largestDifference(result, serial), 1e-10 * (kHeatBottom - kHeatTop));

    settings.method = HeatMethod::explicit_euler;
    const double dt = 0.5 * explicitStableTimeStep(graph, bed.particles);
    HeatSolver solver(settings);
    serial = bed.particles;
    result = bed.particles;
    solver.advance(serial, graph, 20 * dt, dt);
    heat.advance(result, 20 * dt, dt);
    EXPECT_EQ(largestDifference(result, serial), 0.0);
    EXPECT_EQ(heat.balance().wallHeatIn(), solver.balance().wallHeatIn());
}

/// The series sum of the unjittered lattice's columns [W] (all pairs alike, all wall links alike).
double latticeHeatFlow(const HeatLattice& bed, int side, int layers) {
    const ConductanceGraph whole = wholeGraph(bed, HeatSettings{});
    const double k_pair = whole.pairConductance()[0];
    const double k_wall = whole.wallLinkConductance()[0];
    return side * side * (kHeatBottom - kHeatTop) / (2.0 / k_wall + (layers - 1) / k_pair);
}

// The heat stage's bed under MPI (workflow/heatBed, what HeatStage::run calls per saved bed):
// the distributed steady solve gives the lattice's kappa_eff to 1e-10, the implicit run's books
// close, every rank returns the same summary, and rank 0 alone writes the bed's files.
TEST(DistributedHeat, HeatBedGivesTheLatticeKappaAndItsBooksClose) {
    const int side = 5;
    const int layers = 10;
    const HeatLattice bed = heatLattice(side, layers, 0.0, 0);
    CaseConfig config;
    config.material = bed.materials[0];
    config.container.radius = side * 1.99 * kHeatLatticeRadius; // heatLattice's container
    HeatConfig heat;
    heat.solver = HeatSolverKind::Implicit;
    heat.bottom_temperature = kHeatBottom;
    heat.top_temperature = kHeatTop;
    heat.initial_temperature = kHeatInitial;
    heat.duration = 6000.0;
    heat.dt = 300.0;
    heat.probe_interval = 300.0;
    heat.profile_times = std::vector<double>{600.0, 3000.0, 6000.0};
    heat.bins = 5;
    config.heat = heat;
    const Communicator comm;
    const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                      ("tdem-distributed-heat-bed-" + std::to_string(comm.size()));
    if (comm.rank() == 0) {
        std::filesystem::remove_all(dir);
    }
    comm.maxOf(0.0); // every rank past the removal
    const double plate_z = plateHeight(bed.walls);
    Progress quiet(true);
    Json summary = heatBed(config, roundRobinShare(bed.particles, comm), plate_z, dir, quiet);

    const double area = std::numbers::pi * config.container.radius * config.container.radius;
    const double kappa = effectiveConductivity(latticeHeatFlow(bed, side, layers), plate_z, area,
                                               kHeatBottom - kHeatTop);
    EXPECT_NEAR(summary.number("kappa_eff"), kappa, 1e-10 * kappa);
    const double stored = summary.number("stored_heat_change");
    EXPECT_NEAR(stored, summary.number("wall_heat_in"), 1e-12 * std::abs(stored));
    // Every rank's summary is rank 0's.
    const double mine = summary.number("stored_heat_change");
    const std::vector<double> all = comm.allGather(std::span<const double>(&mine, 1));
    for (const double other : all) {
        EXPECT_EQ(other, mine);
    }
    comm.maxOf(0.0); // rank 0 has written
    for (const char* file : {"summary.json", "profile.csv", "probe.csv", "heat.csv", "state.csv"}) {
        EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
    }
}

/// Each own particle's temperature in the share tests: a pattern of the ids, the same for a
/// particle on any rank.
double shareTemperature(std::uint32_t id) {
    return kHeatInitial + static_cast<double>(id % 17) + 0.1 * static_cast<double>(id % 5);
}

// What the heat stage takes of the whole bed, from the ranks' shares (workflow/HeatShare, with
// DistributedHeat's explicit bound and wall path) against the serial functions on the whole bed,
// in air (links up to R / 2 apart) with rattlers: every number the serial bits, every count the
// serial count; and on two or more ranks no rank holds the whole bed (its share and ghosts
// are fewer particles, its network fewer pairs).
TEST(DistributedHeat, ShareSumsGiveTheWholeBedsBits) {
    const HeatLattice bed = heatLattice(7, 9, 0.002, 23);
    HeatSettings settings;
    settings.conductance.gas = GasGap{};
    const double reach = settings.conductance.gas->cutoff;
    PairContacts pairs;
    WallContacts walls;
    findContacts(bed.particles, bed.walls, pairs, walls, reach);
    const ConductanceGraph graph = wholeGraph(bed, settings, reach);
    DistributedHeat heat = distributedOver(bed, settings, reach);
    const Particles& mine = heat.particles();
    const std::size_t n = bed.particles.size();
    EXPECT_EQ(bedCount(mine), n);
    EXPECT_EQ(bedPairCount(mine, heat.pairs(), false), pairs.size());
    const auto touching = static_cast<std::size_t>(
        std::count_if(pairs.overlap.begin(), pairs.overlap.end(), [](double d) { return d > 0; }));
    EXPECT_EQ(bedPairCount(mine, heat.pairs(), true), touching);
    const double plate_z = plateHeight(bed.walls);
    const BulkRegion bulk{
        0.0, plate_z, 0.0, 0.0, 7 * 1.99 * kHeatLatticeRadius, 2.0 * kHeatLatticeRadius};
    EXPECT_EQ(bedMeanCoordination(mine, heat.pairs(), bulk),
              meanCoordination(bed.particles, pairs, bulk));
    EXPECT_EQ(bedBulkSolidFraction(mine, bulk), bulkSolidFraction(bed.particles, bulk));
    const std::size_t plate = *bed.walls.find("plate");
    const double force =
        wallElasticForce(bed.particles, bed.materials, bed.materials.back(), walls, plate);
    EXPECT_GT(force, 0.0);
    EXPECT_EQ(
        bedWallElasticForce(mine, bed.materials, bed.materials.back(), heat.wallContacts(), plate),
        force);
    double radius_sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        radius_sum += bed.particles.radius[k];
    }
    EXPECT_EQ(bedSum(mine, [&](std::size_t i) { return mine.radius[i]; }), radius_sum);
    EXPECT_EQ(heat.explicitBound(), explicitStableTimeStep(graph, bed.particles));

    Particles whole = bed.particles;
    for (std::size_t k = 0; k < n; ++k) {
        whole.temperature[k] = shareTemperature(whole.id[k]);
    }
    std::vector<double> temperature(mine.localCount());
    for (std::size_t i = 0; i < temperature.size(); ++i) {
        temperature[i] = shareTemperature(mine.id[i]);
    }
    const HeightBins bins{0.0, plate_z, 7};
    const BinWeights weights = binVolumes(whole, bins);
    EXPECT_EQ(bedBinTemperature(binVolumes(mine, bins), mine, temperature),
              binTemperature(weights, whole.temperature));
    EXPECT_EQ(bedBinSolidFraction(binVolumes(mine, bins), mine, 0.02),
              binSolidFraction(weights, 0.02));
    EXPECT_EQ(bedStoredHeat(mine), storedHeat(bed.particles));
    if (Communicator().size() > 1) {
        EXPECT_LT(mine.size(), n);
        EXPECT_EQ(heat.graph().particleCount(), mine.size());
        EXPECT_LT(heat.pairs().size(), pairs.size());
    }
}

/// The lattice without its layer `gap` (its spheres left out): no contact crosses it.
HeatLattice withoutLayer(const HeatLattice& bed, int side, int gap) {
    HeatLattice cut = bed;
    cut.particles = Particles();
    for (std::size_t k = 0; k < bed.particles.size(); ++k) {
        if (static_cast<int>(k) / (side * side) != gap) {
            const std::size_t at = cut.particles.add(bed.particles.position[k],
                                                     bed.particles.radius[k], 0, kHeatInitial);
            cut.particles.id[at] = static_cast<std::uint32_t>(at);
        }
    }
    cut.particles.setDerived(cut.materials);
    return cut;
}

// The conducting-path check of the heat stage across the ranks (labels spread through the
// ghosts, no graph gathered) against the serial union-find on the whole bed: a bed with
// rattlers (connected: every sphere but those) and the same lattice cut in two by a missing
// layer (connected: none, so the stage refuses it), the touching counts the serial ones.
TEST(DistributedHeat, WallPathOverTheRanksIsTheSerialOne) {
    const HeatLattice rattling = heatLattice(6, 12, 0.002, 37);
    const HeatLattice broken = withoutLayer(heatLattice(6, 12, 0.0, 0), 6, 5);
    for (const HeatLattice* bed : {&rattling, &broken}) {
        const std::size_t bottom = *bed->walls.find("bottom");
        const std::size_t top = *bed->walls.find("plate");
        const ConductanceGraph graph = wholeGraph(*bed, HeatSettings{});
        const WallPath serial =
            wallPath(graph.particleCount(), graph.pairFirst(), graph.pairSecond(),
                     graph.wallLinkParticle(), graph.wallLinkWall(), bottom, top);
        DistributedHeat heat = distributedOver(*bed, HeatSettings{});
        const WallPath path = heat.wallPath(bottom, top);
        EXPECT_EQ(path.touching_first, serial.touching_first);
        EXPECT_EQ(path.touching_second, serial.touching_second);
        EXPECT_EQ(path.connected, serial.connected);
        EXPECT_EQ(serial.touching_first, 36U);
        EXPECT_EQ(serial.connected == 0, bed == &broken);
        if (bed == &rattling) {
            EXPECT_LT(serial.connected, bed->particles.size());
        }
    }
}

} // namespace tdem::test

#endif
