#include "Bindings.hpp"
#include "tdem/workflow/Pipeline.hpp"
#include "tdem/workflow/Reproduce.hpp"
#include "tdem/workflow/StopSignal.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

namespace py = pybind11;

namespace tdem::python {

namespace {

RunOptions runOptions(const std::filesystem::path& output, int threads, bool resume, bool quiet,
                      bool plots) {
    RunOptions options;
    options.output_dir = output;
    options.threads = threads;
    options.resume = resume;
    options.quiet = quiet;
    options.no_plots = !plots;
    return options;
}

} // namespace

void bindRuns(py::module_& m) {
    m.def(
        "run_case",
        [](const CaseConfig& config, const std::filesystem::path& output, int threads, bool resume,
           bool quiet, bool plots) {
            // Ctrl-C (and a batch system's SIGTERM) stop the run at its next safe point, with a
            // checkpoint, as on the command line; KeyboardInterrupt then reaches the caller.
            const StopSignalScope stop_signals;
            runCase(config, runOptions(output, threads, resume, quiet, plots));
        },
        py::arg("config"), py::arg("output"), py::arg("threads"), py::arg("resume"),
        py::arg("quiet"), py::arg("plots"), py::call_guard<py::gil_scoped_release>());
    m.def(
        "reproduce_study",
        [](const std::string& scale, const std::filesystem::path& output, int threads, bool resume,
           bool quiet, bool plots) {
            const StopSignalScope stop_signals;
            reproduceStudy(scale, runOptions(output, threads, resume, quiet, plots));
        },
        py::arg("scale"), py::arg("output"), py::arg("threads"), py::arg("resume"),
        py::arg("quiet"), py::arg("plots"), py::call_guard<py::gil_scoped_release>());
}

} // namespace tdem::python
