#pragma once

#include "tdem/solver/DemSolver.hpp"
#include "tdem/workflow/Progress.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace tdem {

struct SettleSettings {
    double max_time = 1.0;                     ///< stop after this much simulated time [s]
    double kinetic_energy_per_particle = 1e-9; ///< settled below this mean kinetic energy [J]
    double min_time = 0.0;               ///< no check before this time: spheres start at rest [s]
    std::uint64_t check_interval = 1000; ///< steps between checks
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

/// Where a settle stage began, so that a resumed stage keeps its clock and check cadence.
struct SettleStart {
    double time = 0.0;
    std::uint64_t step = 0;
};

/// Runs the DEM until the bed is at rest (mean kinetic energy below the threshold, checked every
/// check_interval steps after min_time) or the time cap; says which ended it. `on_check` (may be
/// empty) is called at every check after which the stage goes on (a safe point for frames and
/// checkpoints). `resume`: continue a stage that began at that time and step (from a checkpoint
/// written at a check); by default it begins now. `mean_kinetic_energy`: the bed's mean kinetic
/// energy per particle [J], where the solver's particles are not the whole bed (one rank of a
/// distributed run); empty: the solver's.
SettleResult settle(DemSolver& solver, const SettleSettings& settings, Progress& progress,
                    const std::function<void(const SettleStart&)>& on_check = {},
                    std::optional<SettleStart> resume = std::nullopt,
                    const std::function<double()>& mean_kinetic_energy = {});

} // namespace tdem
