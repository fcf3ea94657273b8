#pragma once

#include "tdem/config/CaseConfig.hpp"

#include <filesystem>

namespace tdem {

/// What the command line adds to a case.
struct RunOptions {
    std::filesystem::path output_dir; ///< empty: the case's output.dir
    int threads = 0;                  ///< 0: the case's simulation.threads, then OpenMP's default
    bool quiet = false;               ///< no progress lines
    /// Continue from the newest valid checkpoint in DIR/checkpoints: finished stages are
    /// skipped, an unfinished settle or simulate stage continues where it was.
    bool resume = false;
    bool no_plots = false; ///< --no-plots: no PNG plots, whatever output.plots says
};

/// Runs the stages of a case in order (settle, simulate, compress, heat: those present), writing
/// DIR/<stage>/... and DIR/summary.json (docs/models.md, "Output layout"), then the plots. Throws
/// tdem::Error.
void runCase(const CaseConfig& config, const RunOptions& options);

/// Derived numbers of a case for `tdem check`: one "name: value" per line.
std::string describeCase(const CaseConfig& config);

} // namespace tdem
