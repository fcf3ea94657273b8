#pragma once

#include "tdem/config/CaseConfig.hpp"
#include "tdem/io/Checkpoint.hpp"
#include "tdem/io/Json.hpp"
#include "tdem/io/Vtk.hpp"
#include "tdem/solver/DemSolver.hpp"
#include "tdem/workflow/BedView.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace tdem {

/// The ParaView frames a stage writes (output.vtk, output.vtk_pieces).
enum class Frames {
    none,
    one_file, ///< a .vtp of the whole bed per frame, gathered on the rank that writes
    pieces,   ///< a .vtp per rank of its own particles and rank 0's .pvtp index per frame
};

/// The frames the case's [output] asks for.
Frames framesOf(const OutputConfig& output) noexcept;

/// One stage's output folder with its state.csv, contacts.csv, summary.json and optional
/// ParaView series (docs/models.md, "Output layout").
class StageOutput {
public:
    /// `writes` false: nothing is written but a frame's pieces (the ranks of a distributed run
    /// other than 0).
    StageOutput(std::filesystem::path dir, Frames frames, bool writes = true);

    const std::filesystem::path& dir() const noexcept { return m_dir; }
    /// A ParaView frame of the whole bed in one file (Frames::one_file), on the rank that writes.
    void frame(const Particles& particles, double time);
    /// A ParaView frame in pieces (Frames::pieces) at simulated time `time`: `mine` (this rank's
    /// own particles) as this rank's piece, then, once every rank's piece is whole, the index on
    /// rank 0. Collective.
    void framePieces(const Communicator& comm, const Particles& mine, double time);
    /// For --resume at simulated time `time`: the series keeps its frames up to `time` and
    /// numbers the next one after them, on every rank alike (rank 0 reads the .pvd and, for
    /// frames in pieces, sends what it kept to the others). Nothing without frames. Collective.
    void resumeAt(const Communicator& comm, double time);
    /// The frames the stage writes (on every rank alike, whether or not it writes).
    Frames frames() const noexcept { return m_frames; }
    /// state.csv, contacts.csv (contact-angle PDF, Fig. 5) and summary.json of a bed.
    void save(const DemSolver& solver, const Json& summary) const;

private:
    std::filesystem::path m_dir;
    std::optional<VtkSeries> m_vtk;
    bool m_writes;
    Frames m_frames;
};

/// The stage's output in `dir`: written by the rank that writes (a serial run's one; under MPI
/// rank 0, whose failure to make the folder is every rank's error), not by the others. A stage
/// `resumed` from a checkpoint continues its ParaView series from the run's time
/// (StageOutput::resumeAt); otherwise the series starts again. Collective.
StageOutput openStageOutput(const BedView& view, std::filesystem::path dir, Frames frames,
                            const CheckpointHeader* resumed = nullptr);

/// A frame of the bed as it is now, as the stage writes them: the whole bed in one file, from
/// `gathered` (BedView::whole() of now, when the caller holds it) or else BedView::whole(),
/// written by the rank that writes; or in pieces (StageOutput::framePieces), gathering nothing.
/// Nothing when the stage writes no frames. Collective.
void writeFrame(BedView& view, StageOutput& output, const DemSolver* gathered = nullptr);

/// Bulk packing numbers of the current bed: solid fraction and coordination away from the walls
/// (a 2R margin), between the floor and the top of the bed (the plate if it touches).
Json packingSummary(const CaseConfig& config, const DemSolver& solver);

/// The folder name of a bed saved at `pascal`: "p<bar>", e.g. "p0.28".
std::string pressureLabel(double pascal);

} // namespace tdem
