#pragma once

#include "tdem/io/Checkpoint.hpp"
#include "tdem/io/Json.hpp"
#include "tdem/workflow/RunContext.hpp"

#include <string_view>

namespace tdem {

/// One stage of a run (settle, simulate, compress, heat): a unit with a name, which runs on the
/// run's context and keeps its own typed progress in the checkpoints it writes. The pipeline
/// runs the case's stages in order; with --resume it skips those the checkpoint had finished and
/// continues the one it was written in.
class Stage {
public:
    virtual ~Stage() = default;

    /// The stage's output folder under DIR/ and its name in checkpoints.
    virtual std::string_view name() const noexcept = 0;
    /// Before any stage runs, after a resume restored the solver (`resumed`, else null): what
    /// must be in place for the whole run (coupled heat attaches to the solver here).
    virtual void prepare(RunContext& /*context*/, const CheckpointHeader* /*resumed*/) {}
    /// Runs the stage from its start, or continues it from `resumed`, a checkpoint written inside
    /// it. Writes DIR/<name>/ and returns the stage's summary (DIR/summary.json's entry).
    virtual Json run(RunContext& context, const CheckpointHeader* resumed) = 0;
    /// With --resume, in place of run() when the checkpoint is from a later stage or this one
    /// finished: what later stages need from this one (the compressed beds, say).
    virtual void skip(RunContext& /*context*/, const CheckpointHeader& /*resumed*/) {}
};

} // namespace tdem
