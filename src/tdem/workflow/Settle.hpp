#pragma once

#include "tdem/solver/DemSolver.hpp"
#include "tdem/workflow/Progress.hpp"

#include <cstdint>
#include <string>

namespace tdem {

struct SettleSettings {
    double max_time = 1.0;                     ///< stop after this much simulated time [s]
    double kinetic_energy_per_particle = 1e-9; ///< settled below this mean kinetic energy [J]
    std::uint64_t check_interval = 1000;       ///< steps between checks
};

struct SettleResult {
    bool settled = false; ///< true: the kinetic energy fell below the threshold; false: time cap
    double time = 0.0;    ///< simulated time spent [s]
    std::uint64_t steps = 0;
    double kinetic_energy_per_particle = 0.0; ///< at the end [J]

    std::string endedBy() const {
        return settled ? "kinetic energy below threshold" : "maximum time reached";
    }
};

/// Runs the DEM until the bed is at rest (mean kinetic energy below the threshold) or the time
/// cap; says which ended it. The check skips the first 1000 steps so a bed inserted at rest is
/// not taken as settled before it has fallen.
SettleResult settle(DemSolver& solver, const SettleSettings& settings, Progress& progress);

} // namespace tdem
