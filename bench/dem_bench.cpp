// DEM kernels on the paper's dense bed (7500 glass spheres, R = 2 mm, Rc = 30.5 mm, E = 5e10):
// neighbour-list build and the full DEM step, on 1 and 2 OpenMP threads. Run from the build
// folder: the bed is made once (about a minute) and cached as ./tdem-bench-bed-7500.csv, the file
// `tdem bench` makes and reads too.
#include "tdem/neighbor/NeighborList.hpp"
#include "tdem/solver/DemSolver.hpp"
#include "tdem/workflow/DenseBed.hpp"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <numeric>
#include <omp.h>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace tdem {
namespace {

const DenseBed& denseBed() {
    static const DenseBed bed = [] {
        const DenseBedSpec spec;
        DenseBed made = loadOrMakeDenseBed(
            spec, fmt::format("tdem-bench-bed-{}.csv", spec.count),
            [](const std::string& line) { std::fprintf(stderr, "  %s\n", line.c_str()); });
        const DenseBedStats& s = made.stats;
        std::fprintf(stderr,
                     "dense bed: %zu spheres, height %.4f m, bulk solid fraction %.4f, "
                     "contacts/particle %.3f (+%.3f wall), KE/particle %.2e J; made in %llu "
                     "steps, %.1f s\n",
                     made.particles.size(), s.height, s.solid_fraction, s.contacts_per_particle,
                     s.wall_contacts_per_particle, s.kinetic_energy,
                     static_cast<unsigned long long>(s.steps), s.seconds);
        return made;
    }();
    return bed;
}

double perParticle(std::size_t count, const Particles& p) {
    return static_cast<double>(count) / static_cast<double>(p.size());
}

void neighborBuild(benchmark::State& state) {
    omp_set_num_threads(static_cast<int>(state.range(0)));
    const DenseBed& bed = denseBed();
    const double skin = 0.2 * bed.particles.radius.front(); // the solver's default
    NeighborList list;
    list.build(bed.particles, bed.walls, skin);
    // Each build after the first also carries the history over (the solver's rebuild path).
    for (auto _ : state) {
        list.build(bed.particles, bed.walls, skin);
        benchmark::DoNotOptimize(list.neighbor.data());
    }
    const auto n = static_cast<double>(bed.particles.size());
    state.counters["particles_per_second"] = benchmark::Counter(
        n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["entries_per_particle"] = perParticle(list.pairEntries(), bed.particles);
}

/// `sorted`: the engine's default (particles renumbered along a Morton curve at the first build);
/// otherwise the particles are shuffled (seeded) into a random order, as the bed's random
/// insertion left them before the engine sorted (the making of the bed now runs the sorting
/// engine, so the cached file is stored sorted), and sort_interval = 0 keeps that order: the
/// engine before sorting.
void demStep(benchmark::State& state, bool sorted) {
    omp_set_num_threads(static_cast<int>(state.range(0)));
    const DenseBed& bed = denseBed();
    Particles p = bed.particles;
    Walls walls = bed.walls;
    DemSettings settings;
    settings.dt = 0.2 * rayleighTime(p, bed.materials);
    if (!sorted) {
        settings.sort_interval = 0;
        std::vector<std::uint32_t> order(p.size());
        std::iota(order.begin(), order.end(), 0u);
        std::mt19937_64 rng(2019);
        std::shuffle(order.begin(), order.end(), rng);
        p.permute(order);
    }
    DemSolver solver(p, walls, bed.materials, settings);
    solver.run(20); // history and caches warm
    const std::size_t builds_before = solver.neighbors().builds();
    for (auto _ : state) {
        solver.step();
    }
    PairContacts pairs;
    WallContacts wall_contacts;
    solver.contacts(pairs, wall_contacts);
    const auto n = static_cast<double>(p.size());
    state.counters["particle_steps_per_second"] = benchmark::Counter(
        n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["contacts_per_particle"] = 2.0 * perParticle(pairs.size(), p);
    state.counters["entries_per_particle"] = perParticle(solver.neighbors().pairEntries(), p);
    state.counters["rebuilds"] = static_cast<double>(solver.neighbors().builds() - builds_before);
    // Locality: the mean index distance |j - i| over the list's entries (~n/3 in random order).
    const NeighborList& list = solver.neighbors();
    double gap = 0.0;
    for (std::uint32_t i = 0; i + 1 < list.row_start.size(); ++i) {
        for (std::uint32_t e = list.row_start[i]; e < list.row_start[i + 1]; ++e) {
            gap += static_cast<double>(list.neighbor[e] - i);
        }
    }
    state.counters["mean_index_gap"] = gap / static_cast<double>(list.pairEntries());
}

/// One DemSolver::sortParticles() of the made (random-order) bed: Morton keys, sort, the
/// particles' and the neighbour list's permutation. What sorting adds to a rebuild.
void sortParticles(benchmark::State& state) {
    omp_set_num_threads(1);
    const DenseBed& bed = denseBed();
    DemSettings settings;
    settings.dt = 0.2 * rayleighTime(bed.particles, bed.materials);
    settings.sort_interval = 0;
    // Outside the loop so that the last iteration's solver is freed while the timer is paused.
    std::optional<Particles> p;
    std::optional<Walls> walls;
    std::optional<DemSolver> solver;
    for (auto _ : state) {
        state.PauseTiming();
        solver.reset();
        p = bed.particles;
        walls = bed.walls;
        solver.emplace(*p, *walls, bed.materials, settings);
        state.ResumeTiming();
        solver->sortParticles();
        benchmark::DoNotOptimize(p->position.data());
    }
}

BENCHMARK(sortParticles)
    ->Name("DEM/SortParticles")
    ->Iterations(20)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(neighborBuild)
    ->Name("DEM/NeighborListBuild")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(demStep, sorted, true)
    ->Name("DEM/Step")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(demStep, unsorted, false)
    ->Name("DEM/StepUnsorted")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

} // namespace
} // namespace tdem
