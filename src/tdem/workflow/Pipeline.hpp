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
};

/// Runs the stages of a case in order (settle, simulate, compress, heat: those present), writing
/// DIR/<stage>/... and DIR/summary.json as docs/models.md, "Output layout" lays out. Throws
/// tdem::Error.
void runCase(const CaseConfig& config, const RunOptions& options);

/// PNG plots of every output under `out` (tools/plot.py with Debian's /usr/bin/python3); a
/// missing interpreter or script gives a note on stderr, not an error.
void plotOutputs(const std::filesystem::path& out, bool quiet);

/// Derived numbers of a case for `tdem check`: one "name: value" per line.
std::string describeCase(const CaseConfig& config);

} // namespace tdem
