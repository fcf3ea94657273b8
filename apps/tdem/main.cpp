// The command line: parse arguments, load the case, hand it to the pipeline. No physics here.
#include "tdem/core/Error.hpp"
#include "tdem/io/CaseFile.hpp"
#include "tdem/parallel/Communicator.hpp"
#include "tdem/parallel/MpiSession.hpp"
#include "tdem/workflow/Benchmark.hpp"
#include "tdem/workflow/Decomposition.hpp"
#include "tdem/workflow/Pipeline.hpp"
#include "tdem/workflow/Reproduce.hpp"
#include "tdem/workflow/StopSignal.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fmt/core.h>
#include <optional>
#include <string>

namespace {

/// Seconds a failed rank waits for the others to fail too (MpiSession::everyRankFailed): they
/// are at most a step apart (every step has a collective), far less than this on any machine.
constexpr double kFailureWait_s = 10.0;

/// Prints `message` once and gives the exit status `code`. Under MPI an error every rank found
/// (input read by each, a decision taken on shared values, a failure BedView made every rank's)
/// is printed by rank 0 and every rank exits with `code`; one this rank alone found ends every
/// rank (MPI_Abort) after this rank printed it.
int fail(const std::string& message, int code) {
    const tdem::Communicator world;
    if (world.size() == 1 || tdem::MpiSession::everyRankFailed(kFailureWait_s)) {
        if (world.rank() == 0) {
            fmt::print(stderr, "{}\n", message);
        }
        return code;
    }
    fmt::print(stderr, "{} (on rank {} of {} alone: ending every rank)\n", message, world.rank(),
               world.size());
    std::fflush(stderr);
    tdem::MpiSession::abortAll(code);
}

} // namespace

int main(int argc, char** argv) {
    // MPI only under mpirun: a plain tdem stays one plain process.
    const tdem::MpiSession mpi(argc, argv, true);
    CLI::App app{"tdem: thermal discrete element method for granular beds.\n"
                 "Without a subcommand it runs the built-in default case (a small version of the\n"
                 "paper's study) into ./tdem-out/."};
    app.set_version_flag("--version", TDEM_VERSION);
    app.require_subcommand(0, 1);

    tdem::RunOptions options;
    std::string case_file;
    auto add_run_options = [&](CLI::App* command) {
        command->add_option("-o,--output", options.output_dir,
                            "output folder (default: the case's output.dir)");
        command->add_option("-j,--threads", options.threads, "OpenMP threads (default: all)")
            ->check(CLI::PositiveNumber);
        command->add_flag("-q,--quiet", options.quiet, "no progress lines");
        command->add_flag("--no-plots", options.no_plots, "no PNG plots (output.plots = false)");
    };
    add_run_options(&app);

    CLI::App* run = app.add_subcommand("run", "run the stages of a case file");
    run->add_option("CASE", case_file, "case file (TOML)")->required()->check(CLI::ExistingFile);
    add_run_options(run);
    run->add_flag("--resume", options.resume,
                  "continue from the newest valid checkpoint in DIR/checkpoints");

    CLI::App* check = app.add_subcommand("check", "validate a case file and print derived numbers");
    check->add_option("CASE", case_file, "case file (TOML)")->required()->check(CLI::ExistingFile);
    int check_ranks = 0;
    check
        ->add_option("--ranks", check_ranks,
                     "print the domain decomposition for this many MPI ranks (default: the "
                     "mpirun size, if run under mpirun)")
        ->check(CLI::PositiveNumber);
    std::string check_grid;
    check->add_option("--grid", check_grid, "force the decomposition's grid, PxQxR");

    std::string scale = "small";
    CLI::App* reproduce = app.add_subcommand(
        "reproduce", "the paper's whole study: pack, compress, heat both cases, fit, plot, report");
    reproduce->add_option("--scale", scale, "small (minutes) or paper (7500 spheres, E = 5e10)")
        ->check(CLI::IsMember({"small", "paper"}));
    std::string study_case;
    reproduce
        ->add_option("--case", study_case,
                     "the study of this case file instead of a scale (it needs [compress] and "
                     "[heat]; the temperatures become the paper's two cases)")
        ->check(CLI::ExistingFile)
        ->excludes("--scale");
    add_run_options(reproduce);
    reproduce->add_flag("--resume", options.resume,
                        "continue the stages from the newest valid checkpoint in DIR/checkpoints");

    tdem::BenchmarkOptions bench_options;
    CLI::App* bench = app.add_subcommand(
        "bench", "DEM steps per second on the paper's dense bed, per size and thread count");
    bench
        ->add_option("--particles", bench_options.particles,
                     "bed sizes, e.g. 7500,100000 (default 7500)")
        ->delimiter(',')
        ->check(CLI::PositiveNumber);
    bench->add_option("--threads", bench_options.threads, "e.g. 1,2 (default: 1 and all)")
        ->delimiter(',')
        ->check(CLI::PositiveNumber);
    bench->add_option("--steps", bench_options.steps, "DEM steps per run (default 2000)")
        ->check(CLI::PositiveNumber);
    bench->add_option("--repeats", bench_options.repeats, "runs per rate, median (default 3)")
        ->check(CLI::PositiveNumber);
    bench->add_option("--bed", bench_options.bed_file,
                      "bed cache, {N} = particle count (default tdem-bench-bed-{N}.csv)");
    bench->add_flag("--heat", bench_options.heat, "couple an explicit heat step every step");
    bench->add_option("--gas", bench_options.gas,
                      "with --heat: gas in the gaps (air or helium), the list reaching its cutoff "
                      "(default: vacuum)");
    bench
        ->add_option("--skin", bench_options.skin,
                     "Verlet skin [m] (default: 0.01 diameters of the smallest sphere)")
        ->check(CLI::NonNegativeNumber);
    std::string bench_sum_order;
    bench
        ->add_option("--sum-order", bench_sum_order,
                     "blocks or identity: each particle's pair terms in list order or in its "
                     "partners' id order (default: identity under mpirun, blocks otherwise)")
        ->check(CLI::IsMember({"blocks", "identity"}));
    bench
        ->add_option("--materials", bench_options.materials,
                     "spheres take this many copies of the material in turn: the contact "
                     "pass's path for several materials, same physics (default 1)")
        ->check(CLI::Range(1, 1000));

    std::string bench_grid;
    bench->add_option("--grid", bench_grid,
                      "under mpirun: force the decomposition's grid, PxQxR (default: chosen "
                      "from the bed's extent)");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        if (*bench) {
            for (const auto& [name, order] : tdem::kSumOrderNames) {
                if (name == bench_sum_order) {
                    bench_options.sum_order = order;
                }
            }
            if (!bench_grid.empty()) {
                bench_options.grid = tdem::parseGridShape(bench_grid, "--grid");
            }
            return tdem::benchmarkCommand(bench_options);
        }
        if (*check) {
            const tdem::CaseConfig config = tdem::loadCaseFile(case_file);
            const tdem::Communicator world;
            const int ranks = check_ranks > 0 ? check_ranks : world.size();
            std::optional<tdem::GridShape> grid;
            if (!check_grid.empty()) {
                grid = tdem::parseGridShape(check_grid, "--grid");
            }
            if (world.rank() == 0) {
                fmt::print("{}", tdem::describeCase(config));
                if (ranks > 1 || grid) {
                    fmt::print("{}", tdem::describeDecomposition(config, ranks, grid));
                }
                fmt::print("{}: valid\n", case_file);
            }
            return 0;
        }
        // Only runs poll for a stop signal; `check` and `bench` keep the default (end at once).
        tdem::installStopSignalHandlers();
        if (*reproduce) {
            if (study_case.empty()) {
                tdem::reproduceStudy(scale, options);
            } else {
                tdem::reproduceStudy(tdem::loadCaseFile(study_case), "--case " + study_case,
                                     options);
            }
            return 0;
        }
        const tdem::CaseConfig config = *run ? tdem::loadCaseFile(case_file) : tdem::defaultCase();
        tdem::runCase(config, options);
        return 0;
    } catch (const tdem::StopRequested& e) {
        return fail(fmt::format("tdem: {}", e.what()), 128 + e.signal()); // as a shell reports it
    } catch (const tdem::Error& e) {
        return fail(fmt::format("tdem: error: {}", e.what()), 1);
    } catch (const std::filesystem::filesystem_error& e) {
        // A folder the run cannot create or list, e.g. an output folder below a regular file:
        // the message names the operation, the reason and the path.
        return fail(fmt::format("tdem: error: {}", e.what()), 1);
    } catch (const std::exception& e) {
        return fail(fmt::format("tdem: unexpected error: {}", e.what()), 2);
    }
}
