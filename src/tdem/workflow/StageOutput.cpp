#include "tdem/workflow/StageOutput.hpp"

#include "tdem/analysis/BulkRegion.hpp"
#include "tdem/analysis/ContactStatistics.hpp"
#include "tdem/io/Csv.hpp"
#include "tdem/io/ParticleFile.hpp"

#include <algorithm>
#include <fmt/core.h>

namespace tdem {

Frames framesOf(const OutputConfig& output) noexcept {
    if (!output.vtk) {
        return Frames::none;
    }
    return output.vtk_pieces ? Frames::pieces : Frames::one_file;
}

StageOutput::StageOutput(std::filesystem::path dir, Frames frames, bool writes)
    : m_dir(std::move(dir)), m_writes(writes), m_frames(frames) {
    // Every rank writes pieces, so every rank keeps the series' frame count (the series itself
    // writes nothing until asked).
    if (frames == Frames::pieces || (frames == Frames::one_file && m_writes)) {
        m_vtk.emplace(m_dir, "frames");
    }
    if (m_writes) {
        std::filesystem::create_directories(m_dir);
    }
}

void StageOutput::frame(const Particles& particles, double time) {
    if (m_frames == Frames::one_file && m_vtk) {
        m_vtk->append(particles, time);
    }
}

void StageOutput::framePieces(const Communicator& comm, const Particles& mine, double time) {
    VtkSeries& series = m_vtk.value();
    onFirstRank(comm, [&] { std::filesystem::create_directories(series.pieceFolder()); });
    onEveryRank(comm, [&] { series.writePiece(comm.rank(), mine, time); });
    // onEveryRank() is the barrier: it returns on rank 0 only after every rank has said whether
    // its piece was written (whole, renamed into place), so the index never names a missing piece.
    onFirstRank(comm, [&] { series.appendIndex(comm.size(), time); });
    if (!m_writes) {
        series.countIndex(time);
    }
}

void StageOutput::resumeAt(const Communicator& comm, double time) {
    if (m_frames == Frames::none) {
        return;
    }
    std::string kept;
    onFirstRank(comm, [&] {
        m_vtk.value().resumeAt(time);
        kept = pvdText(m_vtk->frames());
    });
    if (m_frames != Frames::pieces || comm.size() == 1) {
        return; // one file per frame: rank 0 alone holds the series
    }
    // Every rank writes its piece into the next frame's folder, so every rank must number it as
    // rank 0 does: the kept frames go to all, as .pvd text.
    const std::string received = textOf(comm.broadcast(bytesOf(kept)));
    if (!m_writes) {
        m_vtk.value().continueWith(pvdFrames(received, "rank 0's VTK series"));
    }
}

void StageOutput::save(const DemSolver& solver, const Json& summary) const {
    if (!m_writes) {
        return;
    }
    writeParticlesCsv(m_dir / "state.csv", solver.particles());
    PairContacts pairs;
    WallContacts wall_contacts;
    solver.contacts(pairs, wall_contacts);
    if (pairs.size() > 0) {
        const AngleHistogram pdf = contactAnglePdf(pairs, 18); // 5 degree bins
        CsvTable table({"phi", "pdf"});
        for (std::size_t k = 0; k < pdf.centre.size(); ++k) {
            table.addRow({pdf.centre[k], pdf.pdf[k]});
        }
        table.write(m_dir / "contacts.csv");
    }
    writeJsonFile(m_dir / "summary.json", summary);
}

StageOutput openStageOutput(const BedView& view, std::filesystem::path dir, Frames frames,
                            const CheckpointHeader* resumed) {
    std::optional<StageOutput> output;
    view.onWriter([&] { output.emplace(dir, frames); });
    if (!output) {
        output.emplace(std::move(dir), frames, false);
    }
    if (resumed != nullptr) {
        output->resumeAt(view.communicator(), view.time());
    }
    return std::move(*output);
}

void writeFrame(BedView& view, StageOutput& output, const DemSolver* gathered) {
    switch (output.frames()) {
    case Frames::none:
        return;
    case Frames::one_file: {
        const DemSolver& whole = gathered != nullptr ? *gathered : view.whole();
        view.onWriter([&] { output.frame(whole.particles(), whole.time()); });
        return;
    }
    case Frames::pieces:
        output.framePieces(view.communicator(), view.ownParticles(), view.time());
        return;
    }
}

Json packingSummary(const CaseConfig& config, const DemSolver& solver) {
    const Particles& p = solver.particles();
    double top = 0.0;
    double max_radius = 0.0;
    for (std::size_t i = 0; i < p.localCount(); ++i) {
        top = std::max(top, p.position[i].z + p.radius[i]);
        max_radius = std::max(max_radius, p.radius[i]);
    }
    PairContacts pairs;
    WallContacts wall_contacts;
    solver.contacts(pairs, wall_contacts);
    Json summary = Json::object();
    summary["particles"] = p.localCount();
    summary["contacts"] = pairs.size();
    summary["wall_contacts"] = wall_contacts.size();
    summary["bed_top"] = top;
    summary["max_relative_overlap"] = solver.maxRelativeOverlap();
    if (config.container.type == ContainerType::Cylinder) {
        const BulkRegion bulk{0.0, top, 0.0, 0.0, config.container.radius, 2.0 * max_radius};
        if (bulk.volume() > 0.0) {
            summary["solid_fraction"] = bulkSolidFraction(p, bulk);
            summary["coordination"] = meanCoordination(p, pairs, bulk);
        }
    }
    summary["coordination_all"] = meanCoordination(p.localCount(), pairs);
    return summary;
}

std::string pressureLabel(double pascal) {
    return fmt::format("p{:g}", pascal / 1e5);
}

} // namespace tdem
