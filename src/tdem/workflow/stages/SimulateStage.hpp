#pragma once

#include "tdem/workflow/stages/Stage.hpp"

#include <cstdint>

namespace tdem {

/// How far a simulate stage had come: the step it began at.
struct SimulateProgress {
    std::uint64_t start_step = 0;

    CheckpointValues toCheckpoint() const;
    static SimulateProgress fromCheckpoint(const CheckpointHeader& header);
};

/// [simulate]: plain DEM for a fixed duration; DIR/simulate/.
class SimulateStage final : public Stage {
public:
    /// Refuses a case whose stage could never end before anything is written.
    SimulateStage(const CaseConfig& config, double dt);

    std::string_view name() const noexcept override { return "simulate"; }
    Json run(RunContext& context, const CheckpointHeader* resumed) override;

private:
    std::uint64_t m_steps;
};

} // namespace tdem
