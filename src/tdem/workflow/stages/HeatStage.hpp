#pragma once

#include "tdem/workflow/stages/Stage.hpp"

#include <cstddef>

namespace tdem {

/// How far a static heat stage had come: the beds heated, and the plate heights the remaining
/// ones need (their particles are read back from DIR/compress/).
struct HeatProgress {
    std::size_t beds_done = 0;

    CheckpointValues toCheckpoint(const std::vector<SavedBed>& beds) const;
    static HeatProgress fromCheckpoint(const CheckpointHeader& header);
};

/// [heat]: with coupled = false, heats each saved bed (each compressed bed, else the bed as the
/// DEM left it) into DIR/heat/<bed>/ (workflow/HeatBed.hpp), a checkpoint after each. With
/// coupled = true, heat is advanced inside the DEM stages (workflow/CoupledHeat.hpp), its books
/// kept in every checkpoint; the stage writes what they add up to.
class HeatStage final : public Stage {
public:
    std::string_view name() const noexcept override { return "heat"; }
    void prepare(RunContext& context, const CheckpointHeader* resumed) override;
    Json run(RunContext& context, const CheckpointHeader* resumed) override;

private:
    Json runCoupled(RunContext& context) const;
};

} // namespace tdem
