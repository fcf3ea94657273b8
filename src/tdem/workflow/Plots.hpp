#pragma once

#include <filesystem>

namespace tdem {

/// PNG plots of every output under `out`, by the plot script (share/tdem/plot.py, or tools/plot.py
/// in the source tree) with Debian's /usr/bin/python3 (it needs python3-matplotlib). Plots are a
/// convenience: a missing interpreter or script, or a failed script, gives a note on stderr, not a
/// failed run.
void plotOutputs(const std::filesystem::path& out, bool quiet);

} // namespace tdem
