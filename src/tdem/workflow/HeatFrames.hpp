#pragma once

#include "tdem/config/CaseConfig.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/parallel/DistributedHeat.hpp"
#include "tdem/workflow/StageOutput.hpp"

#include <filesystem>
#include <optional>
#include <span>

namespace tdem {

/// The ParaView series of one bed the static heat stage heats (output.vtk), `<dir>/frames.pvd`:
/// the spheres with their temperatures at the times the stage writes frames (docs/case-file.md,
/// [output]). Under MPI each rank holds its share of the bed (DistributedHeat): a frame is the
/// shares gathered on rank 0 in id order (one file), or each rank's share as its piece
/// (output.vtk_pieces), as the DEM stages write theirs.
class HeatFrames {
public:
    /// `distributed`: the bed's distributed network under MPI (several ranks), else null.
    HeatFrames(const OutputConfig& output, const std::filesystem::path& dir,
               const DistributedHeat* distributed);

    /// A frame at heat time `time` [s] of `mine` (this rank's particles: the whole bed on one
    /// rank) with `temperature` (its own particles' temperatures). Nothing when the case writes
    /// no frames, or when the last frame is at `time` already. Collective.
    void write(const Particles& mine, std::span<const double> temperature, double time);

private:
    StageOutput m_output;
    const DistributedHeat* m_distributed;
    std::optional<double> m_last_time;
};

} // namespace tdem
