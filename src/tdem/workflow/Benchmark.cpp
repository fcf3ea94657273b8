#include "tdem/workflow/Benchmark.hpp"

#include "tdem/analysis/ContactStatistics.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/parallel/DistributedDem.hpp"
#include "tdem/parallel/GatheredBed.hpp"
#include "tdem/solver/ContactConduction.hpp"
#include "tdem/solver/DemSolver.hpp"
#include "tdem/workflow/DenseBed.hpp"
#include "tdem/workflow/Progress.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <fmt/format.h>
#include <numeric>
#include <omp.h>
#include <optional>

namespace tdem {
namespace {

std::string bedPath(const std::string& pattern, std::size_t count) {
    std::string path = pattern;
    const std::string key = "{N}";
    for (auto at = path.find(key); at != std::string::npos; at = path.find(key)) {
        path.replace(at, key.size(), std::to_string(count));
    }
    return path;
}

template <class T>
std::size_t heapBytes(const std::vector<T>& v) noexcept {
    return v.capacity() * sizeof(T);
}

std::size_t particleBytes(const Particles& p) {
    std::size_t bytes = 0;
    p.forEachArray([&](const auto& array) { bytes += heapBytes(array); });
    return bytes;
}

/// FNV-1a over the bit patterns of all coordinates and temperatures, in particle order: equal
/// exactly when the final positions and temperatures are bit-identical.
std::uint64_t stateChecksum(const Particles& p) {
    std::uint64_t hash = 14695981039346656037ull;
    auto mix = [&](double value) {
        const auto bits = std::bit_cast<std::uint64_t>(value);
        for (int byte = 0; byte < 8; ++byte) {
            hash ^= (bits >> (8 * byte)) & 0xffu;
            hash *= 1099511628211ull;
        }
    };
    for (const Vec3& x : p.position) {
        mix(x.x);
        mix(x.y);
        mix(x.z);
    }
    for (const double t : p.temperature) {
        mix(t);
    }
    return hash;
}

/// The explicit heat step coupled to every DEM step, in the contact pass: bottom wall hot, the
/// rest adiabatic, so heat flows through the contacts that exist at that step.
void enableBenchHeat(DemSolver& solver, const std::string& gas) {
    const Walls& walls = solver.walls();
    std::vector<WallThermalCondition> conditions(walls.size(), WallThermalCondition::adiabatic());
    if (const auto bottom = walls.find("bottom")) {
        conditions[*bottom] = WallThermalCondition::fixed(373.0);
    }
    Particles& p = solver.particles();
    std::fill(p.temperature.begin(), p.temperature.end(), 293.0);
    ConductanceSettings conductance;
    if (!gas.empty()) {
        conductance.gas = namedGas(gas);
        if (!conductance.gas) {
            throw Error(fmt::format("bench: --gas \"{}\" is no gas of tdem's; use one of {}", gas,
                                    fmt::join(gas_names, ", ")));
        }
    }
    solver.enableConduction(
        ContactConduction(conductance, solver.materials(), std::move(conditions), 1));
}

/// One rank's share of a distributed run and what it sent during the timed steps.
struct RankTraffic {
    double local = 0.0;
    double ghosts = 0.0;
    double entries = 0.0; ///< the rank's pair list entries (its pair work)
    CommTraffic sent;
};

struct Repeat {
    std::vector<RankTraffic> ranks; // under MPI, by rank
    double seconds = 0.0;
    std::uint64_t checksum = 0;
    double contacts_per_particle = 0.0;
    std::size_t rebuilds = 0;
    double entries_per_particle = 0.0;
    std::size_t bytes = 0;
    double kinetic_energy = 0.0;
};

Repeat runOnce(const DenseBed& bed, double dt, const BenchmarkOptions& options) {
    const bool heat = options.heat;
    const std::uint64_t steps = options.steps;
    Particles p = bed.particles;
    Walls walls = bed.walls;
    DemSettings settings;
    settings.dt = dt;
    settings.skin = options.skin;
    settings.sum_order = sumOrderFor(options.sum_order, 1);
    const std::vector<Material> materials(options.materials, bed.materials.front());
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.material[i] = static_cast<std::uint16_t>(i % options.materials);
    }
    DemSolver solver(p, walls, materials, settings);
    if (heat) {
        enableBenchHeat(solver, options.gas);
    }
    const std::size_t builds_before = solver.neighbors().builds();
    const auto start = std::chrono::steady_clock::now();
    solver.run(steps);
    Repeat r;
    r.seconds = secondsSince(start);
    r.rebuilds = solver.neighbors().builds() - builds_before;
    r.entries_per_particle =
        static_cast<double>(solver.neighbors().pairEntries()) / static_cast<double>(p.size());
    if (settings.sum_order == SumOrder::identity) {
        // In id order, as the gathered bed of a distributed run is hashed: the two compare.
        // Sorted, not placed by id: a bed's ids need not be 0 .. N-1.
        Particles by_id = p;
        std::vector<std::uint32_t> order(p.size());
        std::iota(order.begin(), order.end(), 0U);
        std::sort(order.begin(), order.end(),
                  [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });
        by_id.permute(order);
        r.checksum = stateChecksum(by_id);
    } else {
        r.checksum = stateChecksum(p);
    }
    PairContacts pairs;
    WallContacts wall_contacts;
    solver.contacts(pairs, wall_contacts);
    r.contacts_per_particle = meanCoordination(p.size(), pairs);
    r.bytes = particleBytes(p) + solver.memoryBytes();
    for (std::size_t i = 0; i < p.size(); ++i) {
        r.kinetic_energy += 0.5 * p.massOf(i) * norm2(p.velocity[i]);
    }
    return r;
}

/// Every rank's share (local particles and ghosts, `mine` being this rank's) and traffic, by
/// rank, on every rank.
std::vector<RankTraffic> everyRanksTraffic(const Communicator& comm, const DistributedDem& run,
                                           const CommTraffic& sent) {
    const Particles& mine = run.particles();
    const std::size_t local = mine.localCount();
    const std::array<double, 7> values{static_cast<double>(local),
                                       static_cast<double>(mine.size() - local),
                                       static_cast<double>(run.solver().neighbors().pairEntries()),
                                       static_cast<double>(sent.messages),
                                       static_cast<double>(sent.message_bytes),
                                       static_cast<double>(sent.collectives),
                                       static_cast<double>(sent.collective_bytes)};
    const std::vector<double> all = comm.allGather(values);
    std::vector<RankTraffic> ranks(static_cast<std::size_t>(comm.size()));
    for (std::size_t k = 0; k < ranks.size(); ++k) {
        const double* v = all.data() + k * values.size();
        const auto count = [](double x) { return static_cast<std::uint64_t>(x); };
        ranks[k] = {v[0], v[1], v[2], {count(v[3]), count(v[4]), count(v[5]), count(v[6])}};
    }
    return ranks;
}

/// The ranks' shares (particles, ghosts, list entries) and traffic per step (docs/performance.md,
/// "MPI"): what a scaling model of the decomposition starts from.
void printTraffic(std::FILE* out, const std::vector<RankTraffic>& ranks, std::uint64_t steps) {
    fmt::print(out, "{:>10} {:>9} {:>8} {:>8} {:>10} {:>10} {:>10} {:>8} {:>12} {:>12}\n", "rank",
               "local", "ghosts", "g/local", "entries", "messages", "bytes", "B/local",
               "collectives", "coll. bytes");
    const double per_step = 1.0 / static_cast<double>(std::max<std::uint64_t>(steps, 1));
    for (std::size_t k = 0; k < ranks.size(); ++k) {
        const RankTraffic& t = ranks[k];
        const double bytes = static_cast<double>(t.sent.message_bytes) * per_step;
        fmt::print(out,
                   "{:>10} {:>9.0f} {:>8.0f} {:>8.3f} {:>10.0f} {:>10.2f} {:>10.0f} {:>8.2f} "
                   "{:>12.2f} {:>12.1f}\n",
                   k, t.local, t.ghosts, t.ghosts / std::max(t.local, 1.0), t.entries,
                   static_cast<double>(t.sent.messages) * per_step, bytes,
                   bytes / std::max(t.local, 1.0),
                   static_cast<double>(t.sent.collectives) * per_step,
                   static_cast<double>(t.sent.collective_bytes) * per_step);
    }
}

/// runOnce() as one rank of a distributed run (parallel/DistributedDem): the time from a common
/// start to the last rank's end; the checksum, contacts and energy of the gathered bed in id
/// order; entries and bytes summed over the ranks (a pair across a cut is listed on both).
Repeat runOnceDistributed(const DenseBed& bed, double dt, const BenchmarkOptions& options) {
    Particles p = bed.particles;
    const std::vector<Material> materials(options.materials, bed.materials.front());
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.material[i] = static_cast<std::uint16_t>(i % options.materials);
    }
    DemSettings settings;
    settings.dt = dt;
    settings.skin = options.skin;
    DecompositionSettings decomposition;
    if (options.heat && !options.gas.empty()) {
        const std::optional<GasGap> gas = namedGas(options.gas);
        const auto largest = std::max_element(p.radius.begin(), p.radius.end());
        // The list reach enableBenchHeat's gas asks for (ContactConduction::listReach).
        decomposition.list_reach = gas && largest != p.radius.end() ? gas->cutoff * *largest : 0.0;
    }
    settings.sum_order = sumOrderFor(options.sum_order, Communicator{}.size());
    std::optional<DomainGrid> grid;
    if (options.grid) {
        grid = decompositionFor(p, Communicator{}.size(), options.grid, 0.0);
    }
    DistributedDem run(p, bed.walls, materials, settings, grid, decomposition);
    if (options.heat) {
        enableBenchHeat(run.solver(), options.gas);
    }
    const Communicator& comm = run.communicator();
    const std::size_t builds_before = run.solver().neighbors().builds();
    comm.maxOf(0.0); // every rank starts the clock together
    const CommTraffic before = Communicator::traffic();
    const auto start = std::chrono::steady_clock::now();
    run.solver().run(options.steps);
    Repeat r;
    r.ranks = everyRanksTraffic(comm, run, Communicator::traffic().since(before));
    r.seconds = comm.maxOf(secondsSince(start));
    r.rebuilds = run.solver().neighbors().builds() - builds_before;
    const GatheredBed whole(run, GatherTo::every_rank); // each rank reports the same numbers
    const Particles& all = whole.particles();
    r.checksum = stateChecksum(all);
    PairContacts pairs;
    WallContacts wall_contacts;
    whole.solver().contacts(pairs, wall_contacts);
    r.contacts_per_particle = meanCoordination(all.size(), pairs);
    const std::uint64_t mine[2] = {run.solver().neighbors().pairEntries(),
                                   particleBytes(run.particles()) + run.solver().memoryBytes()};
    const std::vector<std::uint64_t> sums = comm.sumOf(mine);
    r.entries_per_particle = static_cast<double>(sums[0]) / static_cast<double>(all.size());
    r.bytes = sums[1];
    for (std::size_t i = 0; i < all.size(); ++i) {
        r.kinetic_energy += 0.5 * all.massOf(i) * norm2(all.velocity[i]);
    }
    return r;
}

/// The dense bed, made (and cached) by rank 0 alone under MPI, then read by the others.
DenseBed benchBed(const DenseBedSpec& spec, const std::string& path) {
    const Communicator comm;
    const auto make = [&] {
        return loadOrMakeDenseBed(
            spec, path, [](const std::string& line) { fmt::print(stderr, "  {}\n", line); });
    };
    if (comm.size() == 1) {
        return make();
    }
    std::optional<DenseBed> bed;
    if (comm.rank() == 0) {
        bed = make();
    }
    comm.maxOf(0.0); // the cache file is whole (atomic) once rank 0 is here
    if (comm.rank() != 0) {
        bed = make();
    }
    return std::move(*bed);
}

std::vector<int> threadCounts(const BenchmarkOptions& options) {
    std::vector<int> threads = options.threads;
    if (threads.empty()) {
        threads = {1, omp_get_max_threads()};
    }
    std::vector<int> unique;
    for (const int t : threads) {
        if (t < 1) {
            throw Error(fmt::format("bench: thread count {} is not positive", t));
        }
        if (std::find(unique.begin(), unique.end(), t) == unique.end()) {
            unique.push_back(t);
        }
    }
    return unique;
}

} // namespace

std::vector<BenchmarkResult> runBenchmark(const BenchmarkOptions& options, std::FILE* out) {
    if (options.particles.empty() || options.steps == 0 || options.repeats < 1 ||
        options.materials < 1 || (!options.gas.empty() && !options.heat)) {
        throw Error("bench: needs at least one particle count, one step, one repeat and one "
                    "material, and --gas needs --heat");
    }
    if (options.particles.size() > 1 && options.bed_file.find("{N}") == std::string::npos) {
        throw Error(fmt::format("bench: with several particle counts the bed file '{}' must "
                                "contain {{N}} (replaced by the count)",
                                options.bed_file));
    }
    const std::vector<int> threads = threadCounts(options);
    const int ranks = Communicator().size();
    if (options.grid && options.grid->count() != ranks) {
        throw Error(fmt::format("bench --grid {}: {} sub-domains for {} rank(s); run under "
                                "mpirun -np {}, or give a grid whose product is the rank count",
                                options.grid->text(), options.grid->count(), ranks,
                                options.grid->count()));
    }
    const int threads_before = omp_get_max_threads();
    std::vector<BenchmarkResult> results;
    for (const std::size_t count : options.particles) {
        DenseBedSpec spec = options.bed_spec;
        spec.count = count;
        const std::string path = bedPath(options.bed_file, count);
        const DenseBed bed = benchBed(spec, path);
        const DenseBedStats& s = bed.stats;
        const double dt = 0.2 * rayleighTime(bed.particles, bed.materials);
        fmt::print(out,
                   "bed {}: {} spheres, height {:.4f} m, bulk solid fraction {:.4f}, "
                   "contacts/particle {:.3f} (+{:.3f} wall); made in {} steps, {:.1f} s\n"
                   "dt = {:.6e} s, {} steps, median of {}{}{}{}\n",
                   path, bed.particles.size(), s.height, s.solid_fraction, s.contacts_per_particle,
                   s.wall_contacts_per_particle, s.steps, s.seconds, dt, options.steps,
                   options.repeats,
                   options.heat ? fmt::format(", explicit heat step every step{}",
                                              options.gas.empty() ? "" : ", gas " + options.gas)
                                : "",
                   options.materials > 1
                       ? fmt::format(", {} copies of the material in turn", options.materials)
                       : "",
                   ranks > 1 ? fmt::format(", {} MPI ranks (checksum of the gathered bed in id "
                                           "order)",
                                           ranks)
                             : "");
        fmt::print(out, "{:>10} {:>7} {:>16} {:>12} {:>8} {:>10} {:>12} {:>18} {:>10}\n",
                   "particles", "threads", "particle-steps/s", "contacts/p", "rebuilds", "bytes/p",
                   "KE [J]", "checksum", "entries/p");
        std::fflush(out);
        for (const int t : threads) {
            omp_set_num_threads(t);
            std::vector<Repeat> repeats;
            repeats.reserve(static_cast<std::size_t>(options.repeats));
            for (int k = 0; k < options.repeats; ++k) {
                repeats.push_back(ranks > 1 ? runOnceDistributed(bed, dt, options)
                                            : runOnce(bed, dt, options));
            }
            BenchmarkResult r;
            r.particles = count;
            r.threads = t;
            r.steps = options.steps;
            r.dt = dt;
            r.checksum = repeats.front().checksum;
            r.repeats_agree = std::all_of(repeats.begin(), repeats.end(), [&](const Repeat& x) {
                return x.checksum == r.checksum;
            });
            r.contacts_per_particle = repeats.front().contacts_per_particle;
            r.rebuilds = repeats.front().rebuilds;
            r.entries_per_particle = repeats.front().entries_per_particle;
            r.kinetic_energy = repeats.front().kinetic_energy;
            r.bytes_per_particle =
                static_cast<double>(repeats.front().bytes) / static_cast<double>(count);
            std::vector<double> seconds;
            seconds.reserve(repeats.size());
            for (const Repeat& x : repeats) {
                seconds.push_back(x.seconds);
            }
            std::nth_element(seconds.begin(),
                             seconds.begin() + static_cast<std::ptrdiff_t>(seconds.size() / 2),
                             seconds.end());
            r.particle_steps_per_second = static_cast<double>(count) *
                                          static_cast<double>(options.steps) /
                                          seconds[seconds.size() / 2];
            fmt::print(
                out,
                "{:>10} {:>7} {:>16.4e} {:>12.3f} {:>8} {:>10.0f} {:>12.4e} {:>016x} {:>10.3f}{}\n",
                r.particles, r.threads, r.particle_steps_per_second, r.contacts_per_particle,
                r.rebuilds, r.bytes_per_particle, r.kinetic_energy, r.checksum,
                r.entries_per_particle, r.repeats_agree ? "" : " (repeats differ)");
            if (ranks > 1) {
                printTraffic(out, repeats.front().ranks, options.steps);
            }
            std::fflush(out);
            results.push_back(r);
        }
    }
    omp_set_num_threads(threads_before);
    return results;
}

int benchmarkCommand(const BenchmarkOptions& options) {
    // Under MPI rank 0 prints; the others run the same steps silently.
    const bool prints = Communicator().rank() == 0;
    std::FILE* quiet = prints ? nullptr : std::fopen("/dev/null", "w");
    const std::vector<BenchmarkResult> results = runBenchmark(options, prints ? stdout : quiet);
    if (quiet != nullptr) {
        std::fclose(quiet);
    }
    bool same = true;
    for (const BenchmarkResult& r : results) {
        const auto first = std::find_if(results.begin(), results.end(),
                                        [&](const auto& x) { return x.particles == r.particles; });
        same = same && r.repeats_agree && r.checksum == first->checksum;
    }
    if (prints) {
        fmt::print("checksums {} across thread counts and repeats\n", same ? "agree" : "DIFFER");
    }
    return same ? 0 : 3;
}

} // namespace tdem
