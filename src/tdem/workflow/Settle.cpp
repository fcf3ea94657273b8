#include "tdem/workflow/Settle.hpp"

#include <algorithm>
#include <cmath>

namespace tdem {

SettleResult settle(DemSolver& solver, const SettleSettings& settings, Progress& progress,
                    const std::function<void(const SettleStart&)>& on_check,
                    std::optional<SettleStart> resume,
                    const std::function<double()>& mean_kinetic_energy) {
    const Particles& particles = solver.particles();
    const double n = static_cast<double>(std::max<std::size_t>(particles.localCount(), 1));
    const SettleStart began = resume.value_or(SettleStart{solver.time(), solver.stepCount()});
    const double start = began.time;
    const std::uint64_t first_step = began.step;
    const std::uint64_t interval = std::max<std::uint64_t>(settings.check_interval, 1);
    SettleResult result;
    progress.start("settle", settings.max_time);
    for (;;) {
        solver.run(interval);
        result.time = solver.time() - start;
        result.steps = solver.stepCount() - first_step;
        result.kinetic_energy_per_particle =
            mean_kinetic_energy ? mean_kinetic_energy() : particles.kineticEnergy() / n;
        progress.update(result.time, solver.stepCount(), result.time / settings.max_time);
        if (result.time >= settings.min_time &&
            result.kinetic_energy_per_particle < settings.kinetic_energy_per_particle) {
            result.settled = true;
            break;
        }
        if (result.time >= settings.max_time) {
            break;
        }
        if (on_check) {
            on_check(began);
        }
    }
    progress.finish(result.endedBy());
    return result;
}

} // namespace tdem
