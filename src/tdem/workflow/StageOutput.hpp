#pragma once

#include "tdem/config/CaseConfig.hpp"
#include "tdem/io/Json.hpp"
#include "tdem/io/Vtk.hpp"
#include "tdem/solver/DemSolver.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace tdem {

/// One stage's output folder with its state.csv, contacts.csv, summary.json and optional
/// ParaView series (docs/models.md, "Output layout").
class StageOutput {
public:
    StageOutput(std::filesystem::path dir, bool vtk);

    const std::filesystem::path& dir() const noexcept { return m_dir; }
    /// A ParaView frame, when the stage writes them.
    void frame(const Particles& particles, double time);
    /// state.csv, contacts.csv (contact-angle PDF, Fig. 5) and summary.json of a bed.
    void save(const DemSolver& solver, const Json& summary) const;

private:
    std::filesystem::path m_dir;
    std::optional<VtkSeries> m_vtk;
};

/// Bulk packing numbers of the current bed: solid fraction and coordination away from the walls
/// (a 2R margin), between the floor and the top of the bed (the plate if it touches).
Json packingSummary(const CaseConfig& config, const DemSolver& solver);

/// The folder name of a bed saved at `pascal`: "p<bar>", e.g. "p0.28".
std::string pressureLabel(double pascal);

} // namespace tdem
