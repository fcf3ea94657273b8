// The command line: parse arguments, load the case, hand it to the pipeline. No physics here.
#include "tdem/core/Error.hpp"

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cstdio>

int main(int argc, char** argv) {
    CLI::App app{"tdem: thermal discrete element method for granular beds"};
    app.set_version_flag("--version", TDEM_VERSION);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        fmt::print("tdem {}\n", TDEM_VERSION);
        return 0;
    } catch (const tdem::Error& e) {
        fmt::print(stderr, "tdem: error: {}\n", e.what());
        return 1;
    }
}
