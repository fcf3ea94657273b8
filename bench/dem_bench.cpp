// DEM kernels on the paper's dense bed (7500 glass spheres, R = 2 mm, Rc = 30.5 mm, E = 5e10):
// neighbour-list build and the full DEM step, on 1 and 2 OpenMP threads. Run from the build
// folder: the bed is made once (seconds) and cached as ./tdem-bench-bed-7500.csv, the file
// `tdem bench` makes and reads too.
#include "tdem/neighbor/NeighborList.hpp"
#include "tdem/solver/DemSolver.hpp"
#include "tdem/workflow/DenseBed.hpp"

#include <algorithm>
#include <array>
#include <benchmark/benchmark.h>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <numeric>
#include <omp.h>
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

/// The same bed with particles renumbered in cell order (cells of one diameter, x fastest, then
/// y, then z), so that neighbours are mostly close in memory. The engine does not sort; this
/// measures what sorting would give (the made bed is numbered in random insertion order).
const DenseBed& sortedDenseBed() {
    static const DenseBed bed = [] {
        DenseBed sorted = denseBed();
        Particles& p = sorted.particles;
        const double cell = 2.0 * p.radius.front();
        auto key = [&](std::uint32_t i) {
            const Vec3& x = p.position[i];
            return std::array<long, 3>{std::lround(std::floor(x.z / cell)),
                                       std::lround(std::floor(x.y / cell)),
                                       std::lround(std::floor(x.x / cell))};
        };
        std::vector<std::uint32_t> order(p.size());
        std::iota(order.begin(), order.end(), 0u);
        std::stable_sort(order.begin(), order.end(),
                         [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
        p.permute(order);
        return sorted;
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

void demStep(benchmark::State& state, bool sorted) {
    omp_set_num_threads(static_cast<int>(state.range(0)));
    const DenseBed& bed = sorted ? sortedDenseBed() : denseBed();
    Particles p = bed.particles;
    Walls walls = bed.walls;
    DemSettings settings;
    settings.dt = 0.2 * rayleighTime(p, bed.materials);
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
}

BENCHMARK(neighborBuild)
    ->Name("DEM/NeighborListBuild")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(demStep, as_made, false)
    ->Name("DEM/Step")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(demStep, cell_sorted, true)
    ->Name("DEM/StepCellSorted")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

} // namespace
} // namespace tdem
