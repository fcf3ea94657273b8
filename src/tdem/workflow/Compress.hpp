#pragma once

#include "tdem/solver/DemSolver.hpp"
#include "tdem/workflow/Progress.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace tdem {

struct CompressSettings {
    double plate_speed = 0.004;           ///< downward plate speed [m/s]
    std::vector<double> target_pressures; ///< ascending [Pa]
    double relax_time = 0.0;              ///< plate held still this long before a save [s]
    double container_radius = 0.0;        ///< pressure = F / (pi Rc^2) [m]
    double start_gap = 0.0;               ///< plate starts this far above the highest sphere [m]
    std::uint64_t record_interval = 1000; ///< steps between rows of the plate curve
    double max_time = 0.0;                ///< give up after this long (0: no cap) [s]
};

/// One row of plate.csv.
struct PlateSample {
    double time;     ///< [s]
    double plate_z;  ///< [m]
    double force;    ///< upward force of the bed on the plate [N]
    double pressure; ///< force / (pi Rc^2) [Pa]
};

/// The state of the stage when a target pressure is reached (after relaxing, if asked).
struct TargetReached {
    std::size_t index;      ///< into target_pressures
    double target_pressure; ///< [Pa]
    PlateSample plate;      ///< at the save
    double height_decrease; ///< plate travel since it first touched the bed [m]
};

/// What the stage has done so far; at its end, the result. A checkpoint stores it so that a
/// resumed stage continues where it was.
struct CompressResult {
    std::vector<PlateSample> plate_curve;
    std::vector<TargetReached> targets;
    bool touched = false;               ///< the plate has felt the bed
    double first_contact_plate_z = 0.0; ///< [m]
    double start_time = 0.0;            ///< simulated time the stage began (for max_time) [s]
};

/// Called after each plate.csv row and after each saved bed (`target_saved`), between steps:
/// where the caller checks health and writes checkpoints.
using CompressSafePoint = std::function<void(const CompressResult& so_far, bool target_saved)>;

/// Lowers the wall called "plate" from just above the bed at `plate_speed`. Each time the plate
/// pressure reaches the next target (ascending) the plate optionally stops for `relax_time`,
/// then `on_target` is called with the solver in the state to save; the stage ends after the
/// last target. Throws tdem::Error if there is no plate, or if the plate gets within one
/// diameter of the floor or the time cap passes before the last target. `resume`: the state of
/// a stage restored from a checkpoint (solver and plate as they were then), to continue it.
CompressResult compress(DemSolver& solver, const CompressSettings& settings, Progress& progress,
                        const std::function<void(const TargetReached&)>& on_target,
                        const CompressSafePoint& at_safe_point = {},
                        std::optional<CompressResult> resume = std::nullopt);

} // namespace tdem
