#pragma once

#include "tdem/solver/DemSolver.hpp"
#include "tdem/workflow/Progress.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace tdem {

struct CompressSettings {
    double plate_speed = 0.004;             ///< downward plate speed [m/s]
    std::vector<double> target_pressures;   ///< ascending [Pa]
    double relax_time = 0.0;                ///< plate held still this long before a save [s]
    double container_radius = 0.0;          ///< pressure = F / (pi Rc^2) [m]
    double start_gap = 0.0;                 ///< plate starts this far above the highest sphere [m]
    std::uint64_t record_interval = 1000;   ///< steps between rows of the plate curve
    double max_time = 0.0;                  ///< give up after this long (0: no cap) [s]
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
    std::size_t index;        ///< into target_pressures
    double target_pressure;   ///< [Pa]
    PlateSample plate;        ///< at the save
    double height_decrease;   ///< plate travel since it first touched the bed [m]
};

struct CompressResult {
    std::vector<PlateSample> plate_curve;
    std::vector<TargetReached> targets;
    double first_contact_plate_z = 0.0; ///< [m]
};

/// Lowers the wall called "plate" from just above the bed at `plate_speed`. Each time the plate
/// pressure reaches the next target (ascending) the plate optionally stops for `relax_time`,
/// then `on_target` is called with the solver in the state to save; the stage ends after the
/// last target. Throws tdem::Error if there is no plate, or if the plate gets within one
/// diameter of the floor or the time cap passes before the last target.
CompressResult compress(DemSolver& solver, const CompressSettings& settings, Progress& progress,
                        const std::function<void(const TargetReached&)>& on_target);

} // namespace tdem
