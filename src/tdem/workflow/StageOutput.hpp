#pragma once

#include "tdem/config/CaseConfig.hpp"
#include "tdem/io/Json.hpp"
#include "tdem/io/Vtk.hpp"
#include "tdem/solver/DemSolver.hpp"
#include "tdem/workflow/BedView.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace tdem {

/// One stage's output folder with its state.csv, contacts.csv, summary.json and optional
/// ParaView series (docs/models.md, "Output layout").
class StageOutput {
public:
    /// `writes` false: nothing is written (the ranks of a distributed run other than 0).
    StageOutput(std::filesystem::path dir, bool vtk, bool writes = true);

    const std::filesystem::path& dir() const noexcept { return m_dir; }
    /// A ParaView frame, when the stage writes them.
    void frame(const Particles& particles, double time);
    /// Whether the stage writes frames (on every rank alike, whether or not it writes).
    bool framing() const noexcept { return m_framing; }
    /// state.csv, contacts.csv (contact-angle PDF, Fig. 5) and summary.json of a bed.
    void save(const DemSolver& solver, const Json& summary) const;

private:
    std::filesystem::path m_dir;
    std::optional<VtkSeries> m_vtk;
    bool m_writes;
    bool m_framing;
};

/// The stage's output in `dir`: written by the rank that writes (a serial run's one; under MPI
/// rank 0, whose failure to make the folder is every rank's error), not by the others.
/// Collective.
StageOutput openStageOutput(const BedView& view, std::filesystem::path dir, bool vtk);

/// A frame of the whole bed as it is now (BedView::whole()), written by the rank that writes;
/// nothing when the stage writes no frames. Collective.
void writeFrame(BedView& view, StageOutput& output);

/// Bulk packing numbers of the current bed: solid fraction and coordination away from the walls
/// (a 2R margin), between the floor and the top of the bed (the plate if it touches).
Json packingSummary(const CaseConfig& config, const DemSolver& solver);

/// The folder name of a bed saved at `pascal`: "p<bar>", e.g. "p0.28".
std::string pressureLabel(double pascal);

} // namespace tdem
