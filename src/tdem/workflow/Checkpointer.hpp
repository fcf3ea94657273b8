#pragma once

#include "tdem/config/CaseConfig.hpp"
#include "tdem/io/Checkpoint.hpp"
#include "tdem/solver/DemSolver.hpp"
#include "tdem/solver/HealthCheck.hpp"
#include "tdem/workflow/BedView.hpp"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tdem {

/// Owns when and how a run's checkpoints are written (DIR/checkpoints/, the newest two kept) and
/// how a run resumes from them. Stages call safePoint() between steps: the blow-up check, then a
/// checkpoint once output.checkpoint_interval wall seconds or output.checkpoint_steps steps have
/// passed, or at once when a stop signal is pending (StopSignal.hpp: it then throws
/// StopRequested); and finished() at their end. A run that blows up stops with the cause and
/// keeps its last good checkpoint.
class Checkpointer {
public:
    /// Adds what it keeps beside a stage's progress to every checkpoint (coupled heat's books).
    using Contributor = std::function<void(CheckpointValues&)>;

    /// runOn() names the solver the run steps, before the first safePoint().
    Checkpointer(std::filesystem::path folder, std::string case_toml, const OutputConfig& output);

    /// Restores `solver` from the newest valid checkpoint (skipping damaged ones with a note on
    /// stderr) and returns its header. nullopt, with a note on stderr, when the folder holds no
    /// checkpoint file at all (the run starts from the beginning); tdem::Error when it holds
    /// only damaged ones or the case has changed.
    std::optional<CheckpointHeader> resume(DemSolver& solver);

    /// From now on the run steps `solver` and writes through `view` (the solver given to
    /// resume() restores a checkpoint; under MPI it is the whole bed's serial solver, and the
    /// run steps this rank's DistributedDem). Under MPI every decision (blow-up, a stop signal,
    /// a checkpoint due) is taken alike on every rank, and rank 0 writes the checkpoint from the
    /// gathered bed (GatheredBed): particles in id order, histories by id pair, so it restores
    /// onto any rank count, one included.
    void runOn(const DemSolver& solver, BedView& view);

    void addContributor(Contributor contributor);

    /// The blow-up check; then, when one is due or `now`, a checkpoint of `stage` with
    /// `progress()` (called only then: it may write the files the checkpoint refers to). With a
    /// stop signal pending, the checkpoint and then StopRequested.
    void safePoint(std::string_view stage, const std::function<CheckpointValues()>& progress,
                   bool now = false);
    /// A checkpoint whether or not one is due.
    void write(std::string_view stage, CheckpointValues progress);
    /// The stage's last checkpoint: its progress and "done", so a resumed run skips it.
    void finished(std::string_view stage, CheckpointValues progress = {});

private:
    bool due() const;
    /// Whether a checkpoint is due (`now`, a stop signal, or due()), the same answer on every rank.
    bool dueEverywhere(bool now, int signal) const;

    std::filesystem::path m_folder;
    std::string m_case_toml;
    double m_interval_s;
    std::uint64_t m_every_steps;
    const DemSolver* m_solver = nullptr;
    BedView* m_view = nullptr;
    HealthLimits m_limits;
    std::vector<Contributor> m_contributors;
    std::chrono::steady_clock::time_point m_last_time;
    std::uint64_t m_last_step = 0;
};

/// Whether a checkpoint's stage had finished (Checkpointer::finished wrote it).
bool stageFinished(const CheckpointHeader& header);

} // namespace tdem
