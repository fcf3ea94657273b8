#include "tdem/workflow/stages/HeatStage.hpp"

#include "tdem/io/Csv.hpp"
#include "tdem/workflow/HeatStage.hpp"
#include "tdem/workflow/StopSignal.hpp"
#include "tdem/workflow/stages/CompressStage.hpp"

#include <algorithm>
#include <chrono>
#include <fmt/core.h>

namespace tdem {

namespace fs = std::filesystem;

CheckpointValues HeatProgress::toCheckpoint(const std::vector<SavedBed>& beds) const {
    std::vector<double> plate_z;
    plate_z.reserve(beds.size());
    for (const SavedBed& bed : beds) {
        plate_z.push_back(bed.plate_z);
    }
    CheckpointValues values;
    putSavedPlateHeights(values, plate_z);
    values.emplace_back("beds_done", static_cast<double>(beds_done));
    return values;
}

HeatProgress HeatProgress::fromCheckpoint(const CheckpointHeader& header) {
    return {static_cast<std::size_t>(header.progressValue("beds_done").value_or(0.0))};
}

namespace {

/// Coupled heat's books go on from the checkpoint's, with heat.csv as it was written beside it.
/// `speaks`: this rank prints the warnings (rank 0 under MPI: one line, not one per rank).
void restoreCoupledBooks(CoupledHeat& coupled, const fs::path& books,
                         const CheckpointHeader& resumed, double time, bool speaks) {
    const bool have_table = fs::exists(books);
    const bool restored = coupled.restore(
        resumed, have_table ? readCsvTable(books) : CsvTable(coupled.books().columns()));
    if (!speaks) {
        return;
    }
    if (!restored) {
        fmt::print(stderr,
                   "tdem: warning: the checkpoint holds no coupled heat books (an older tdem "
                   "wrote it); they start again at t = {:.6g} s\n",
                   time);
    } else if (!have_table) {
        fmt::print(stderr,
                   "tdem: warning: {} is missing: the heat totals go on, its rows before t = "
                   "{:.6g} s are lost\n",
                   books.string(), time);
    }
}

/// The one bed heated when no compress stage saved any: the bed as the DEM left it, under the
/// plate (which rests on the highest sphere when none was placed). Under MPI each rank's share
/// (BedView::heatShare), the highest sphere the highest over the ranks (collective).
SavedBed bedAsLeft(RunContext& context) {
    Particles particles = context.view.heatShare();
    double plate_z = plateHeight(context.solver.walls());
    if (!context.config.compress && !context.config.container.plate_z) {
        plate_z = 0.0;
        for (std::size_t i = 0; i < particles.localCount(); ++i) {
            plate_z = std::max(plate_z, particles.position[i].z + particles.radius[i]);
        }
        plate_z = context.view.communicator().maxOf(plate_z);
    }
    return {"", std::move(particles), plate_z};
}

} // namespace

void HeatStage::prepare(RunContext& context, const CheckpointHeader* resumed) {
    if (!context.config.heat->coupled) {
        return;
    }
    CoupledHeat& coupled = context.coupled.emplace(context.config, context.solver, &context.view);
    context.solver.setAfterStep([&coupled] { coupled.afterStep(); });
    const fs::path books = context.out / name() / "heat.csv";
    const BedView& view = context.view;
    context.checkpointer.addContributor([&coupled, &view, books](CheckpointValues& values) {
        view.onWriter([&] {
            fs::create_directories(books.parent_path());
            coupled.books().write(books);
        });
        for (auto& value : coupled.checkpointValues()) {
            values.push_back(std::move(value));
        }
    });
    if (resumed) {
        restoreCoupledBooks(coupled, books, *resumed, context.solver.time(), view.writes());
    }
}

Json HeatStage::runCoupled(RunContext& context) const {
    const fs::path dir = context.out / name();
    Json summary = context.coupled->summary(); // collective under MPI: every rank
    context.view.onWriter([&] {
        fs::create_directories(dir);
        context.coupled->books().write(dir / "heat.csv");
        writeJsonFile(dir / "summary.json", summary);
    });
    return summary;
}

Json HeatStage::run(RunContext& context, const CheckpointHeader* resumed) {
    if (context.coupled) {
        return runCoupled(context);
    }
    const auto start = std::chrono::steady_clock::now();
    std::vector<SavedBed>& beds = context.saved_beds;
    if (beds.empty()) {
        beds.push_back(bedAsLeft(context));
    }
    const HeatProgress began = resumed ? HeatProgress::fromCheckpoint(*resumed) : HeatProgress{};
    Json heated = Json::array();
    for (std::size_t k = 0; k < beds.size(); ++k) {
        SavedBed& bed = beds[k];
        // The checkpoint after the last heated bed is as far as a resume can come back to.
        stopIfRequested(fmt::format("{} (bed {})", name(), bed.label));
        const fs::path dir = context.out / name() / bed.label;
        Json summary = k < began.beds_done ? readJsonFile(dir / "summary.json")
                                           : heatBed(context.config, std::move(bed.particles),
                                                     bed.plate_z, dir, context.progress);
        summary["bed"] = bed.label;
        heated.push(summary);
        // A checkpoint after each heated bed (the DEM state is unchanged): a resumed stage
        // skips those.
        if (k >= began.beds_done && k + 1 < beds.size()) {
            context.checkpointer.write(name(), HeatProgress{k + 1}.toCheckpoint(beds));
        }
    }
    Json summary = Json::object();
    summary["beds"] = heated;
    summary["wall_time_s"] = secondsSince(start);
    context.checkpointer.finished(name(), HeatProgress{beds.size()}.toCheckpoint(beds));
    return summary;
}

} // namespace tdem
