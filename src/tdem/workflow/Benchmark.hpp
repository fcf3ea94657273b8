#pragma once

#include "tdem/parallel/DomainGrid.hpp"
#include "tdem/solver/SumOrder.hpp"
#include "tdem/workflow/DenseBed.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace tdem {

/// `tdem bench`: DEM steps on the paper's dense bed (workflow/DenseBed.hpp) at several sizes and
/// thread counts.
struct BenchmarkOptions {
    std::vector<std::size_t> particles{7500};
    std::vector<int> threads; ///< empty: 1 and omp_get_max_threads()
    std::uint64_t steps = 2000;
    int repeats = 3; ///< the rate reported is the median
    /// Cache of the bed; "{N}" is replaced by the particle count (required with several sizes).
    std::string bed_file = "tdem-bench-bed-{N}.csv";
    /// Couples an explicit heat step every DEM step, inside the contact pass (ContactConduction:
    /// bottom wall isothermal, the other walls adiabatic).
    bool heat = false;
    /// With `heat`: the gas in the gaps (a name of gas_names; thermal/GasGap.hpp), its lens
    /// conducting beside the contacts and the list reaching its cutoff; empty: vacuum.
    std::string gas;
    /// Verlet skin [m]; 0: the solver's default (0.01 diameters of the smallest sphere).
    double skin = 0.0;
    /// The spheres take this many copies of the bed's material in turn: from 2, the contact
    /// pass's path for several materials (constants looked up per pair), with the same physics,
    /// so the same checksum.
    std::size_t materials = 1;
    /// The contact pass's sum order (SumOrder); absent: sumOrderFor the rank count.
    std::optional<SumOrder> sum_order;
    /// Under MPI, the decomposition's grid (its product the rank count); absent: chosen from the
    /// bed's extent (decompositionFor).
    std::optional<GridShape> grid;
    /// The bed to make (default: the paper's); its count is replaced by each of `particles`.
    DenseBedSpec bed_spec;
};

/// One size at one thread count.
struct BenchmarkResult {
    std::size_t particles = 0;
    int threads = 0;
    std::uint64_t steps = 0;
    double dt = 0.0;                      ///< [s]
    double particle_steps_per_second = 0; ///< median over the repeats
    double contacts_per_particle = 0.0;   ///< 2 pairs / N at the end
    std::size_t rebuilds = 0;             ///< neighbour-list rebuilds during the timed steps
    double entries_per_particle = 0.0;    ///< pair entries of the (half) neighbour list / N
    double bytes_per_particle = 0.0;      ///< particle arrays + solver arrays + neighbour list
    /// Translational kinetic energy sum m v^2 / 2 at the end [J] (what LIGGGHTS and LAMMPS print
    /// as ke), to check that peers run the same physics.
    double kinetic_energy = 0.0;
    /// FNV-1a hash of the final positions' and temperatures' bits: equal on every thread count
    /// and repeat.
    std::uint64_t checksum = 0;
    bool repeats_agree = true; ///< every repeat ended with the same checksum
};

/// Runs the benchmark, printing the bed and one table row per result to `out` as it goes
/// (progress of bed making to stderr). Throws tdem::Error on bad options.
std::vector<BenchmarkResult> runBenchmark(const BenchmarkOptions& options, std::FILE* out = stdout);

/// The exit status of `tdem bench`: runs it and returns 0, or 3 when the checksums differ
/// between thread counts or repeats (results must not depend on them).
int benchmarkCommand(const BenchmarkOptions& options);

} // namespace tdem
