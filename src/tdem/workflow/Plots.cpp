#include "tdem/workflow/Plots.hpp"

#include "tdem/workflow/DataFiles.hpp"

#include <cstdlib>
#include <fmt/core.h>
#include <string>

namespace tdem {

namespace fs = std::filesystem;

void plotOutputs(const fs::path& out, bool quiet) {
    const fs::path script = dataFile("plot.py", "tools/plot.py");
    const fs::path python = "/usr/bin/python3";
    if (script.empty() || !fs::exists(python)) {
        fmt::print(stderr, "tdem: no plots ({} missing)\n",
                   script.empty() ? "the plot script, share/tdem/plot.py" : python.string());
        return;
    }
    if (!quiet) {
        fmt::print(stderr, "tdem: plotting with {}\n", script.string());
    }
    const std::string command = fmt::format("'{}' '{}' '{}'{}", python.string(), script.string(),
                                            out.string(), quiet ? " >/dev/null" : "");
    if (std::system(command.c_str()) != 0) {
        fmt::print(stderr, "tdem: the plot script failed (command: {})\n", command);
    }
}

} // namespace tdem
