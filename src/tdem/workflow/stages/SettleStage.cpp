#include "tdem/workflow/stages/SettleStage.hpp"

#include "tdem/workflow/StageOutput.hpp"

#include <chrono>

namespace tdem {

CheckpointValues SettleProgress::toCheckpoint() const {
    return {{"start_time", start.time},
            {"start_step", static_cast<double>(start.step)},
            {"last_frame_step", static_cast<double>(last_frame)}};
}

SettleProgress SettleProgress::fromCheckpoint(const CheckpointHeader& header) {
    return {{header.progressValue("start_time").value_or(0.0),
             static_cast<std::uint64_t>(header.progressValue("start_step").value_or(0.0))},
            static_cast<std::uint64_t>(header.progressValue("last_frame_step").value_or(0.0))};
}

SettleStage::SettleStage(const CaseConfig& config, double dt)
    : m_settings{config.settle->max_time, config.settle->kinetic_energy_per_particle,
                 config.settle->min_time,
                 stepsFor(config.settle->check_interval, dt, config, "settle.check_interval")},
      m_frame_every(stepsFor(config.output.vtk_interval, dt, config, "output.vtk_interval")) {
    stepsFor(config.settle->max_time, dt, config, "settle.max_time");
}

Json SettleStage::run(RunContext& context, const CheckpointHeader* resumed) {
    const auto start = std::chrono::steady_clock::now();
    DemSolver& solver = context.solver;
    StageOutput output = openStageOutput(context.view, context.out / name(),
                                         framesOf(context.config.output), resumed);
    std::optional<SettleStart> from;
    std::uint64_t last_frame = 0;
    if (resumed) {
        const SettleProgress saved = SettleProgress::fromCheckpoint(*resumed);
        from = saved.start;
        last_frame = saved.last_frame;
    }
    const SettleResult result = settle(
        solver, m_settings, context.progress,
        [&](const SettleStart& began) {
            if (solver.stepCount() - last_frame >= m_frame_every) {
                writeFrame(context.view, output);
                last_frame = solver.stepCount();
            }
            context.checkpointer.safePoint(name(), [&] {
                return SettleProgress{began, last_frame}.toCheckpoint();
            });
        },
        from,
        context.view.distributed()
            ? std::function<double()>([&] { return context.view.meanKineticEnergy(); })
            : std::function<double()>{});
    writeFrame(context.view, output);
    // The summary of the whole bed, on the rank that writes (under MPI the others hold none).
    const DemSolver& whole = context.view.whole();
    Json summary = Json::object();
    context.view.onWriter([&] {
        summary = packingSummary(context.config, whole);
        summary["ended_by"] = result.endedBy();
        summary["settled"] = result.settled;
        summary["time"] = result.time;
        summary["steps"] = result.steps;
        summary["kinetic_energy_per_particle"] = result.kinetic_energy_per_particle;
        summary["wall_time_s"] = secondsSince(start);
        output.save(whole, summary);
    });
    context.checkpointer.finished(name());
    return summary;
}

} // namespace tdem
