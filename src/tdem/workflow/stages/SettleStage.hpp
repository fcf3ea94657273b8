#pragma once

#include "tdem/workflow/Settle.hpp"
#include "tdem/workflow/stages/Stage.hpp"

namespace tdem {

/// How far a settle stage had come when a checkpoint was written: where it began, so that a
/// resumed stage keeps its clock and check cadence, and the step of its last ParaView frame, so
/// that it keeps its frame cadence.
struct SettleProgress {
    SettleStart start;
    std::uint64_t last_frame = 0;

    CheckpointValues toCheckpoint() const;
    static SettleProgress fromCheckpoint(const CheckpointHeader& header);
};

/// [settle]: the inserted spheres fall and come to rest (workflow/Settle.hpp); DIR/settle/.
class SettleStage final : public Stage {
public:
    /// Refuses a case whose stage could never end before anything is written.
    SettleStage(const CaseConfig& config, double dt);

    std::string_view name() const noexcept override { return "settle"; }
    Json run(RunContext& context, const CheckpointHeader* resumed) override;

private:
    SettleSettings m_settings;
    std::uint64_t m_frame_every;
};

} // namespace tdem
