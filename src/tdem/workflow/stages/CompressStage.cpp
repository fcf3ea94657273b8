#include "tdem/workflow/stages/CompressStage.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/io/Csv.hpp"
#include "tdem/io/ParticleFile.hpp"
#include "tdem/workflow/BedShare.hpp"
#include "tdem/workflow/BedStress.hpp"
#include "tdem/workflow/StageOutput.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/core.h>

namespace tdem {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::string_view kSavedBeds = "targets_reached";

std::string indexed(std::string_view name, std::size_t k) {
    return fmt::format("{}_{}", name, k);
}

void writePlateCurve(const fs::path& file, const std::vector<PlateSample>& curve) {
    CsvTable plate({"time", "plate_z", "force", "pressure"});
    for (const PlateSample& s : curve) {
        plate.addRow({s.time, s.plate_z, s.force, s.pressure});
    }
    plate.write(file);
}

} // namespace

void putSavedPlateHeights(CheckpointValues& values, std::span<const double> plate_z) {
    values.emplace_back(kSavedBeds, static_cast<double>(plate_z.size()));
    for (std::size_t k = 0; k < plate_z.size(); ++k) {
        values.emplace_back(indexed("plate_z", k), plate_z[k]);
    }
}

std::vector<double> savedPlateHeights(const CheckpointHeader& header) {
    const auto count = static_cast<std::size_t>(header.progressValue(kSavedBeds).value_or(0.0));
    std::vector<double> plate_z;
    for (std::size_t k = 0; k < count; ++k) {
        const auto z = header.progressValue(indexed("plate_z", k));
        if (!z) {
            throw Error(fmt::format("--resume: the checkpoint has no plate height for bed {}", k));
        }
        plate_z.push_back(*z);
    }
    return plate_z;
}

CheckpointValues CompressProgress::toCheckpoint(const CompressResult& so_far) {
    CheckpointValues values{{"touched", so_far.touched ? 1.0 : 0.0},
                            {"first_contact_plate_z", so_far.first_contact_plate_z},
                            {"start_time", so_far.start_time}};
    std::vector<double> plate_z;
    for (const TargetReached& t : so_far.targets) {
        plate_z.push_back(t.plate.plate_z);
    }
    putSavedPlateHeights(values, plate_z);
    for (std::size_t k = 0; k < so_far.targets.size(); ++k) {
        const TargetReached& t = so_far.targets[k];
        values.emplace_back(indexed("time", k), t.plate.time);
        values.emplace_back(indexed("force", k), t.plate.force);
        values.emplace_back(indexed("pressure", k), t.plate.pressure);
        values.emplace_back(indexed("height_decrease", k), t.height_decrease);
    }
    return values;
}

CompressResult CompressProgress::fromCheckpoint(const CheckpointHeader& header,
                                                std::span<const double> target_pressures,
                                                double now) {
    CompressResult state;
    state.touched = header.progressValue("touched").value_or(0.0) != 0.0;
    state.first_contact_plate_z = header.progressValue("first_contact_plate_z").value_or(0.0);
    state.start_time = header.progressValue("start_time").value_or(now);
    const std::vector<double> plate_z = savedPlateHeights(header);
    for (std::size_t k = 0; k < plate_z.size() && k < target_pressures.size(); ++k) {
        const auto value = [&](std::string_view name) {
            return header.progressValue(indexed(name, k)).value_or(NAN);
        };
        state.targets.push_back({k,
                                 target_pressures[k],
                                 {value("time"), plate_z[k], value("force"), value("pressure")},
                                 value("height_decrease")});
    }
    return state;
}

CompressStage::CompressStage(const CaseConfig& config, double dt)
    : CompressStage(config, *config.compress, dt) {}

CompressStage::CompressStage(const CaseConfig& config, const CompressConfig& c, double dt,
                             bool held_targets)
    : m_heat_after(config.heat && !config.heat->coupled) {
    m_settings.held_targets = held_targets;
    m_settings.plate_speed = c.plate_speed;
    m_settings.approach_speed = approachSpeed(c);
    m_settings.target_pressures = c.target_pressures;
    m_settings.relax_time = c.stop_at_targets ? c.relax_time : 0.0;
    m_settings.container_radius = config.container.radius;
    m_settings.start_gap = c.start_gap;
    m_settings.record_interval =
        stepsFor(c.record_interval, dt, config, "compress.record_interval");
}

void CompressStage::loadSavedBeds(RunContext& context, const CheckpointHeader& resumed) const {
    if (!m_heat_after) {
        return;
    }
    const std::vector<double> plate_z = savedPlateHeights(resumed);
    for (std::size_t k = 0; k < plate_z.size(); ++k) {
        const std::string label = pressureLabel(m_settings.target_pressures.at(k));
        // Under MPI each rank reads its share of the file alone.
        context.saved_beds.push_back(
            {label,
             readBedShare(context.out / name() / label / "state.csv", context.view.communicator()),
             plate_z[k]});
    }
}

void CompressStage::skip(RunContext& context, const CheckpointHeader& resumed) {
    loadSavedBeds(context, resumed);
}

CompressResult CompressStage::restore(RunContext& context, const CheckpointHeader& resumed) const {
    CompressResult state = CompressProgress::fromCheckpoint(resumed, m_settings.target_pressures,
                                                            context.solver.time());
    const CsvTable curve = readCsvTable(context.out / name() / "plate.csv");
    for (std::size_t r = 0; r < curve.rows() && curve.at(r, 0) <= context.solver.time(); ++r) {
        state.plate_curve.push_back(
            {curve.at(r, 0), curve.at(r, 1), curve.at(r, 2), curve.at(r, 3)});
    }
    loadSavedBeds(context, resumed);
    return state;
}

Json CompressStage::run(RunContext& context, const CheckpointHeader* resumed) {
    const auto start = Clock::now();
    DemSolver& solver = context.solver;
    // The whole bed's largest radius (as made: radii do not change), the same on every rank.
    m_settings.approach_margin = kApproachMargin * context.bed.largest_radius;
    StageOutput output = openStageOutput(context.view, context.out / name(),
                                         framesOf(context.config.output), resumed);
    std::optional<CompressResult> so_far;
    if (resumed) {
        so_far = restore(context, *resumed);
    }
    auto bed_start = Clock::now();
    const auto save_bed = [&](const TargetReached& t) {
        StageOutput bed_output = openStageOutput(
            context.view, output.dir() / pressureLabel(t.target_pressure), Frames::none);
        // The whole bed on the rank that writes; its summary and files there.
        const DemSolver& whole = context.view.whole();
        const double wall_time = secondsSince(bed_start);
        bed_start = Clock::now();
        context.view.onWriter([&] {
            Json summary = packingSummary(context.config, whole);
            summary["target_pressure"] = t.target_pressure;
            summary["pressure"] = t.plate.pressure;
            summary["force"] = t.plate.force;
            summary["plate_z"] = t.plate.plate_z;
            summary["height_decrease"] = t.height_decrease;
            summary["time"] = t.plate.time;
            addBedLoad(summary, bedLoad(whole, m_settings.container_radius));
            summary["wall_time_s"] = wall_time;
            bed_output.save(whole, summary);
        });
        writeFrame(context.view, output, &whole);
        if (m_heat_after) {
            // Under MPI each rank keeps its share: the heat stage builds its network from those.
            context.saved_beds.push_back(
                {pressureLabel(t.target_pressure), context.view.heatShare(), t.plate.plate_z});
        }
    };
    const auto safe_point = [&](const CompressResult& state, bool target_saved) {
        // A checkpoint after each saved bed but the last (the stage's own follows).
        const bool last = state.targets.size() == m_settings.target_pressures.size();
        context.checkpointer.safePoint(
            name(),
            [&] {
                context.view.onWriter(
                    [&] { writePlateCurve(output.dir() / "plate.csv", state.plate_curve); });
                return CompressProgress::toCheckpoint(state);
            },
            target_saved && !last);
    };
    const CompressResult result =
        compress(solver, m_settings, context.progress, save_bed, safe_point, std::move(so_far));
    // The beds' summaries from their files, so a resumed stage lists them as a whole one (the
    // rank that writes reads them: the run's summary.json is its).
    Json summary = Json::object();
    context.view.onWriter([&] {
        writePlateCurve(output.dir() / "plate.csv", result.plate_curve);
        Json beds = Json::array();
        for (const TargetReached& t : result.targets) {
            beds.push(
                readJsonFile(output.dir() / pressureLabel(t.target_pressure) / "summary.json"));
        }
        summary["first_contact_plate_z"] = result.first_contact_plate_z;
        summary["beds"] = beds;
        summary["wall_time_s"] = secondsSince(start);
        writeJsonFile(output.dir() / "summary.json", summary);
    });
    context.checkpointer.finished(name(), CompressProgress::toCheckpoint(result));
    return summary;
}

} // namespace tdem
