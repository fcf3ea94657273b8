#include "tdem/workflow/Checkpointer.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/workflow/StopSignal.hpp"

#include <fmt/core.h>
#include <omp.h>

namespace tdem {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
constexpr std::string_view kDone = "done";
constexpr std::size_t kKeep = 2; // a newest file damaged later still leaves one to resume
} // namespace

Checkpointer::Checkpointer(fs::path folder, std::string case_toml, const OutputConfig& output)
    : m_folder(std::move(folder)), m_case_toml(std::move(case_toml)),
      m_interval_s(output.checkpoint_interval), m_every_steps(output.checkpoint_steps),
      m_last_time(Clock::now()) {}

std::optional<CheckpointHeader> Checkpointer::resume(DemSolver& solver) {
    std::size_t damaged = 0;
    // Every rank of a distributed run reads the same files: one of them tells.
    const bool tells = Communicator().rank() == 0;
    const auto file = newestValidCheckpoint(
        m_folder, [&damaged, tells](const fs::path& skipped, const std::string& why) {
            ++damaged;
            if (tells)
                fmt::print(stderr, "tdem: skipping checkpoint {}: {}\n", skipped.string(), why);
        });
    if (!file && damaged == 0) {
        // Killed before its first checkpoint (a requeued batch job): nothing to lose, so start
        // from the beginning, as GROMACS's -cpi does, rather than make the job script branch.
        if (tells)
            fmt::print(stderr,
                       "tdem: --resume: no checkpoint in {} yet; starting from the beginning\n",
                       m_folder.string());
        return std::nullopt;
    }
    if (!file) {
        // Damaged files are real work that a fresh run would bury: refuse, change nothing.
        throw Error(fmt::format(
            "--resume: no valid checkpoint in {}: {} checkpoint file(s) there, none reads back "
            "whole (see above); nothing was changed. Restore a good copy, or move them aside to "
            "start afresh",
            m_folder.string(), damaged));
    }
    if (readCheckpointHeader(*file).case_toml != m_case_toml) {
        throw Error(fmt::format("--resume: the case has changed since {} was written; run the "
                                "original case, or start afresh without --resume",
                                file->string()));
    }
    CheckpointHeader header = restoreCheckpoint(*file, solver);
    if (tells)
        fmt::print(stderr, "tdem: resuming from {} (stage {} {}, step {}, t = {:.6g} s)\n",
                   file->string(), header.stage, stageFinished(header) ? "finished" : "unfinished",
                   solver.stepCount(), solver.time());
    m_last_step = solver.stepCount();
    return header;
}

void Checkpointer::runOn(const DemSolver& solver, BedView& view) {
    m_solver = &solver;
    m_view = &view;
    m_last_step = solver.stepCount();
}

void Checkpointer::addContributor(Contributor contributor) {
    m_contributors.push_back(std::move(contributor));
}

bool Checkpointer::due() const {
    const double since = std::chrono::duration<double>(Clock::now() - m_last_time).count();
    return since >= m_interval_s ||
           (m_every_steps > 0 && m_solver->stepCount() - m_last_step >= m_every_steps);
}

bool Checkpointer::dueEverywhere(bool now, int signal) const {
    const bool mine = now || signal != 0 || due();
    // The wall clock differs between ranks: a checkpoint when any rank finds one due.
    return m_view != nullptr && m_view->distributed() ? m_view->communicator().anyOf(mine) : mine;
}

void Checkpointer::safePoint(std::string_view stage,
                             const std::function<CheckpointValues()>& progress, bool now) {
    const auto health = [this] { checkHealth(*m_solver, m_solver->walls(), m_limits); };
    if (m_view != nullptr) {
        m_view->together(health); // each rank checks its own; every rank stops if one fails
    } else {
        health();
    }
    // Safe points run between steps, outside the parallel regions; should one ever run on a
    // team, only the master thread's acts on a signal, so the checkpoint is written once.
    int signal = omp_get_thread_num() == 0 ? pendingStopSignal() : 0;
    if (m_view != nullptr && m_view->distributed()) {
        // mpirun forwards a signal to every rank, not at the same step: the first seen counts.
        signal = static_cast<int>(m_view->communicator().maxOf(signal));
    }
    if (dueEverywhere(now, signal)) {
        write(stage, progress());
    }
    if (signal != 0) {
        throw StopRequested(signal,
                            fmt::format("{}: checkpoint written at {} step {}; resume "
                                        "with --resume",
                                        stopSignalName(signal), stage, m_solver->stepCount()));
    }
}

void Checkpointer::write(std::string_view stage, CheckpointValues progress) {
    for (const Contributor& contributor : m_contributors) {
        contributor(progress);
    }
    const auto write_from = [&](const DemSolver& state) {
        fs::create_directories(m_folder);
        writeCheckpoint(checkpointPath(m_folder, state.stepCount()),
                        CheckpointHeader{std::string(stage), std::move(progress), m_case_toml, ""},
                        state);
        pruneCheckpoints(m_folder, kKeep);
    };
    if (m_view != nullptr) {
        const DemSolver& whole = m_view->whole();
        m_view->onWriter([&] { write_from(whole); });
    } else {
        write_from(*m_solver);
    }
    m_last_time = Clock::now();
    m_last_step = m_solver->stepCount();
}

void Checkpointer::finished(std::string_view stage, CheckpointValues progress) {
    progress.emplace_back(kDone, 1.0);
    write(stage, std::move(progress));
}

bool stageFinished(const CheckpointHeader& header) {
    return header.progressValue(kDone).value_or(0.0) != 0.0;
}

} // namespace tdem
