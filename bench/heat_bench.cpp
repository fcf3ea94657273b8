// Heat-conduction kernels on a 7500-sphere bed like the paper's (R = 2 mm in a 30.5 mm cylinder):
// an FCC packing with every neighbour pressed by 1 um, bottom wall and top plate isothermal
// (500 K / 400 K), side adiabatic, particles at 300 K.
//   BM_HeatExplicitStep   one forward-Euler step; counter contact_updates = links per second
//   BM_HeatGraphRebuild   rebuilding the network from unchanged contacts (coupled-mode cost)
//   BM_HeatToSteady/<method>/<dt>  steps from 300 K until every particle is within 0.01 K of
//                         the steady solution (checked every 10 steps); counters steps, simulated_s
//   BM_HeatSteadySolve    the steady network solve
#include "tdem/neighbor/ContactSearch.hpp"
#include "tdem/solver/HeatSolver.hpp"
#include "tdem/solver/HeatStability.hpp"
#include "tdem/solver/HeatSteady.hpp"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <cmath>
#include <vector>

namespace tdem {
namespace {

struct BenchBed {
    Particles particles;
    std::vector<Material> materials{Material{}};
    Walls walls;
    std::vector<WallThermalCondition> conditions{WallThermalCondition::fixed(500.0),
                                                 WallThermalCondition::adiabatic(),
                                                 WallThermalCondition::fixed(400.0)};
    PairContacts pairs;
    WallContacts wall_contacts;
    ConductanceGraph graph;
    std::vector<double> steady_temperature;

    BenchBed() {
        const double radius = 0.002;
        const double container = 0.0305;
        const double overlap = 1e-6;
        const double cell = (2.0 * radius - overlap) * std::sqrt(2.0); // FCC cube edge
        const int half = static_cast<int>(container / cell) + 1;
        struct Site {
            double x, y, z;
        };
        std::vector<Site> sites;
        const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
        for (int k = 0; k < 40; ++k) {
            for (int j = -half; j <= half; ++j) {
                for (int i = -half; i <= half; ++i) {
                    for (const auto& b : basis) {
                        const double x = (i + b[0]) * cell;
                        const double y = (j + b[1]) * cell;
                        if (std::hypot(x, y) <= container - radius) {
                            sites.push_back({x, y, radius - overlap + (k + b[2]) * cell});
                        }
                    }
                }
            }
        }
        std::sort(sites.begin(), sites.end(), [](const Site& a, const Site& b) {
            return a.z != b.z ? a.z < b.z : (a.y != b.y ? a.y < b.y : a.x < b.x);
        });
        sites.resize(7500);
        // Fill the last layer only partly: put the plate on the highest complete layer below.
        double top = 0.0;
        for (const Site& s : sites) {
            particles.add({s.x, s.y, s.z}, radius, 0, 300.0);
            top = std::max(top, s.z);
        }
        particles.setDerived(materials);
        walls = cylinderContainer(container, top + radius - overlap);
        findContacts(particles, walls, pairs, wall_contacts);
        graph.build(particles, materials, pairs, wall_contacts, conditions, {});
        Particles copy = particles;
        solveSteadyState(copy, graph);
        steady_temperature = copy.temperature;
    }

    double distanceToSteady(const std::vector<double>& temperature) const {
        double worst = 0.0;
        for (std::size_t p = 0; p < temperature.size(); ++p) {
            worst = std::max(worst, std::abs(temperature[p] - steady_temperature[p]));
        }
        return worst;
    }
};

// The distance to steady is checked every few steps only, so it does not dominate explicit runs.
constexpr std::size_t check_every = 10;

BenchBed& bed() {
    static BenchBed instance;
    return instance;
}

void BM_HeatExplicitStep(benchmark::State& state) {
    BenchBed& b = bed();
    Particles particles = b.particles;
    HeatSolver solver;
    const double dt = 0.9 * explicitStableTimeStep(b.graph, particles);
    for (auto _ : state) {
        solver.step(particles, b.graph, dt);
        benchmark::DoNotOptimize(particles.temperature.data());
    }
    state.counters["particles"] = static_cast<double>(particles.size());
    state.counters["pairs"] = static_cast<double>(b.graph.pairCount());
    state.counters["wall_links"] = static_cast<double>(b.graph.wallLinkCount());
    state.counters["dt_s"] = dt;
    state.counters["contact_updates"] = benchmark::Counter(
        static_cast<double>(b.graph.linkCount()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_HeatExplicitStep)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_HeatGraphRebuild(benchmark::State& state) {
    BenchBed& b = bed();
    ConductanceGraph graph;
    for (auto _ : state) {
        graph.build(b.particles, b.materials, b.pairs, b.wall_contacts, b.conditions, {});
        benchmark::DoNotOptimize(graph.pairConductance().data());
    }
    state.counters["contacts"] = benchmark::Counter(static_cast<double>(b.graph.linkCount()),
                                                    benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_HeatGraphRebuild)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_HeatToSteady(benchmark::State& state) {
    BenchBed& b = bed();
    HeatSettings settings;
    settings.method = static_cast<HeatMethod>(state.range(0));
    // Explicit runs at 0.9 of its bound; the others at the dt given.
    const double dt = settings.method == HeatMethod::explicit_euler
                          ? 0.9 * explicitStableTimeStep(b.graph, b.particles)
                          : static_cast<double>(state.range(1));
    std::size_t steps = 0;
    std::size_t factorizations = 0;
    for (auto _ : state) {
        state.PauseTiming();
        Particles particles = b.particles;
        HeatSolver solver(settings);
        state.ResumeTiming();
        for (steps = 1; steps <= 1000000; ++steps) {
            solver.step(particles, b.graph, dt);
            if (steps % check_every == 0 && b.distanceToSteady(particles.temperature) < 0.01) {
                break;
            }
        }
        factorizations = solver.factorizationCount();
    }
    state.counters["factorizations"] = static_cast<double>(factorizations);
    state.counters["steps"] = static_cast<double>(steps);
    state.counters["simulated_s"] = static_cast<double>(steps) * dt;
}
// method: 0 explicit, 1 backward Euler, 2 Crank-Nicolson (HeatMethod order).
BENCHMARK(BM_HeatToSteady)
    ->ArgNames({"method", "dt_s"})
    ->Args({0, 0})
    ->Args({1, 30})
    ->Args({1, 100})
    ->Args({2, 30})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_HeatSteadySolve(benchmark::State& state) {
    BenchBed& b = bed();
    Particles particles = b.particles;
    for (auto _ : state) {
        const SteadyState steady = solveSteadyState(particles, b.graph);
        benchmark::DoNotOptimize(steady.wall_heat_flow.data());
    }
}
BENCHMARK(BM_HeatSteadySolve)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

} // namespace
} // namespace tdem
