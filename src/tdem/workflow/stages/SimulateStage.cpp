#include "tdem/workflow/stages/SimulateStage.hpp"

#include "tdem/workflow/StageOutput.hpp"

#include <algorithm>
#include <chrono>
#include <fmt/core.h>

namespace tdem {

CheckpointValues SimulateProgress::toCheckpoint() const {
    return {{"start_step", static_cast<double>(start_step)}};
}

SimulateProgress SimulateProgress::fromCheckpoint(const CheckpointHeader& header) {
    return {static_cast<std::uint64_t>(header.progressValue("start_step").value_or(0.0))};
}

SimulateStage::SimulateStage(const CaseConfig& config, double dt)
    : m_steps(stepsFor(config.simulate->duration, dt, config, "simulate.duration")) {}

Json SimulateStage::run(RunContext& context, const CheckpointHeader* resumed) {
    const auto start = std::chrono::steady_clock::now();
    DemSolver& solver = context.solver;
    StageOutput output = openStageOutput(context.view, context.out / name(),
                                         framesOf(context.config.output), resumed);
    const std::uint64_t chunk = std::max<std::uint64_t>(1, m_steps / 100);
    const SimulateProgress began =
        resumed ? SimulateProgress::fromCheckpoint(*resumed) : SimulateProgress{solver.stepCount()};
    context.progress.start("simulate", context.config.simulate->duration);
    for (std::uint64_t done = solver.stepCount() - began.start_step; done < m_steps;) {
        const std::uint64_t now = std::min(chunk, m_steps - done);
        solver.run(now);
        done += now;
        context.progress.update(solver.time(), solver.stepCount(),
                                static_cast<double>(done) / static_cast<double>(m_steps));
        if (done < m_steps) {
            context.checkpointer.safePoint(name(), [&] { return began.toCheckpoint(); });
        }
    }
    context.progress.finish(fmt::format("{} steps", m_steps));
    writeFrame(context.view, output);
    // The summary of the whole bed, on the rank that writes (under MPI the others hold none).
    const DemSolver& whole = context.view.whole();
    Json summary = Json::object();
    context.view.onWriter([&] {
        summary = packingSummary(context.config, whole);
        summary["time"] = solver.time();
        const Particles& particles = whole.particles();
        summary["kinetic_energy_per_particle"] =
            particles.kineticEnergy() / static_cast<double>(particles.localCount());
        summary["wall_time_s"] = secondsSince(start);
        output.save(whole, summary);
    });
    context.checkpointer.finished(name());
    return summary;
}

} // namespace tdem
