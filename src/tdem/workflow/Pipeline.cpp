#include "tdem/workflow/Pipeline.hpp"

#include "tdem/analysis/BulkRegion.hpp"
#include "tdem/analysis/ContactStatistics.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/io/AtomicFile.hpp"
#include "tdem/io/CaseFile.hpp"
#include "tdem/io/Checkpoint.hpp"
#include "tdem/io/Csv.hpp"
#include "tdem/io/Json.hpp"
#include "tdem/io/ParticleFile.hpp"
#include "tdem/io/Vtk.hpp"
#include "tdem/neighbor/ContactSearch.hpp"
#include "tdem/solver/DemSolver.hpp"
#include "tdem/solver/HealthCheck.hpp"
#include "tdem/workflow/Compress.hpp"
#include "tdem/workflow/CoupledHeat.hpp"
#include "tdem/workflow/HeatStage.hpp"
#include "tdem/workflow/Insertion.hpp"
#include "tdem/workflow/Settle.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fmt/core.h>
#include <numbers>
#include <omp.h>
#include <optional>

namespace tdem {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Everything a run holds: the bed, its container, materials (0: particles, 1: walls).
struct Bed {
    Particles particles;
    Walls walls;
    std::vector<Material> materials;
};

std::vector<Material> caseMaterials(const CaseConfig& config) {
    return {config.material, config.wall_material.value_or(config.material)};
}

Bed makeBed(const CaseConfig& config) {
    Bed bed;
    bed.materials = caseMaterials(config);
    const ContainerConfig& container = config.container;
    if (config.particles.file) {
        bed.particles = readParticleFile(*config.particles.file).particles;
    } else {
        const ParticlesConfig& p = config.particles;
        // The case reader has checked that the region fits below container.height.
        const double height =
            insertionHeight(p.count, p.radius, container.radius, p.insertion_solid_fraction);
        insertRandomSpheres(bed.particles, p.count, p.radius, {container.radius, 0.0, height},
                            p.seed, 0, config.heat ? config.heat->initial_temperature : 0.0);
    }
    if (container.type == ContainerType::Cylinder) {
        bed.walls =
            cylinderContainer(container.radius, container.plate_z.value_or(container.height), 1);
    }
    return bed;
}

DemSolver makeSolver(const CaseConfig& config, Bed& bed) {
    const auto [min_r, max_r] =
        std::minmax_element(bed.particles.radius.begin(), bed.particles.radius.end());
    DemSettings settings;
    settings.gravity = config.simulation.gravity;
    settings.dt = mechanicalTimeStep(config.simulation, config.material, *min_r);
    settings.skin = neighborSkin(config.simulation, *max_r);
    // A chosen skin is kept; the default grows up to a radius while spheres fall fast.
    settings.max_skin = config.simulation.neighbor_skin ? settings.skin : *max_r;
    return DemSolver(bed.particles, bed.walls, bed.materials, settings);
}

/// Mechanical steps in `duration` (at least one). More than any run could take (10^11: weeks
/// even for a small bed) means the step is far too small, a radius or modulus far off (dt
/// scales with the smallest radius): an error naming `key`, before a run that would never end.
std::uint64_t stepsFor(double duration, double dt, const CaseConfig& config, std::string_view key) {
    constexpr double kMostSteps = 1e11;
    const double steps = duration / dt;
    if (!(steps <= kMostSteps)) {
        throw Error({config.source.string(), 0, std::string(key)},
                    fmt::format("{:.4g} s is {:.3g} mechanical steps of dt = {:.3g} s, more than "
                                "any run can take ({:.0e}); dt comes from the smallest radius "
                                "and the material: check the radii (particles.radius or the "
                                "bed file) and material.youngs_modulus",
                                duration, steps, dt, kMostSteps));
    }
    return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(steps)));
}

double plateHeight(const Walls& walls) {
    const auto plate = walls.find("plate");
    return plate ? std::get<PlaneWall>(walls.walls[*plate].shape).point.z : 0.0;
}

/// Bulk packing numbers of the current bed: solid fraction and coordination away from the walls
/// (a 2R margin), between the floor and the top of the bed (the plate if it touches).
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

/// One stage's output folder with its state.csv, summary.json and optional ParaView series.
class StageOutput {
public:
    StageOutput(fs::path dir, bool vtk) : m_dir(std::move(dir)) {
        fs::create_directories(m_dir);
        if (vtk) {
            m_vtk.emplace(m_dir, "frames");
        }
    }
    const fs::path& dir() const noexcept { return m_dir; }
    void frame(const Particles& particles, double time) {
        if (m_vtk) {
            m_vtk->append(particles, time);
        }
    }
    /// state.csv, contacts.csv (contact-angle PDF, Fig. 5) and summary.json of a bed.
    void save(const DemSolver& solver, const Json& summary) const {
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

private:
    fs::path m_dir;
    std::optional<VtkSeries> m_vtk;
};

std::string pressureLabel(double pascal) {
    return fmt::format("p{:g}", pascal / 1e5);
}

} // namespace

/// PNG plots of everything in `out`, by the project's matplotlib script. Plots are a convenience:
/// a machine without Debian's python3-matplotlib gets a note, not a failed run.
void plotOutputs(const fs::path& out, bool quiet) {
    const fs::path script = fs::path(TDEM_SOURCE_DIR) / "tools" / "plot.py";
    const fs::path python = "/usr/bin/python3";
    if (!fs::exists(script) || !fs::exists(python)) {
        fmt::print(stderr, "tdem: no plots ({} or {} missing)\n", script.string(), python.string());
        return;
    }
    const std::string command = fmt::format("'{}' '{}' '{}'{}", python.string(), script.string(),
                                            out.string(), quiet ? " >/dev/null" : "");
    if (std::system(command.c_str()) != 0) {
        fmt::print(stderr, "tdem: the plot script failed (command: {})\n", command);
    }
}

void runCase(const CaseConfig& config, const RunOptions& options) {
    const fs::path out = options.output_dir.empty() ? config.output.dir : options.output_dir;
    const int threads = options.threads > 0 ? options.threads : config.simulation.threads;
    if (threads > 0) {
        omp_set_num_threads(threads);
    }
    fs::create_directories(out);
    Progress progress(options.quiet);
    const auto run_start = Clock::now();

    Bed bed = makeBed(config);
    DemSolver solver = makeSolver(config, bed);
    // A stage that could never end is refused before anything is written.
    if (config.settle) {
        stepsFor(config.settle->max_time, solver.dt(), config, "settle.max_time");
    }
    if (config.simulate) {
        stepsFor(config.simulate->duration, solver.dt(), config, "simulate.duration");
    }
    const std::string case_toml = toToml(config);
    const fs::path checkpoints = out / "checkpoints";
    std::optional<CheckpointHeader> resumed;
    if (options.resume) {
        const auto file =
            newestValidCheckpoint(checkpoints, [](const fs::path& skipped, const std::string& why) {
                fmt::print(stderr, "tdem: skipping checkpoint {}: {}\n", skipped.string(), why);
            });
        if (!file) {
            throw Error(fmt::format("--resume: no valid checkpoint in {}; run without --resume "
                                    "to start afresh",
                                    checkpoints.string()));
        }
        if (readCheckpointHeader(*file).case_toml != case_toml) {
            throw Error(fmt::format("--resume: the case has changed since {} was written; run "
                                    "the original case, or start afresh without --resume",
                                    file->string()));
        }
        resumed = restoreCheckpoint(*file, solver);
        fmt::print(stderr, "tdem: resuming from {} (stage {} {}, step {}, t = {:.6g} s)\n",
                   file->string(), resumed->stage,
                   resumed->progressValue("done") ? "finished" : "unfinished", solver.stepCount(),
                   solver.time());
    }
    writeFileAtomic(out / "case.toml", case_toml);

    // Stages in order; with --resume those before the checkpoint's stage are skipped, and that
    // stage too if it had finished.
    enum class Plan { Skip, Continue, Fresh };
    const std::vector<std::string> order{"settle", "simulate", "compress", "heat"};
    auto plan = [&](const std::string& stage) {
        if (!resumed) {
            return Plan::Fresh;
        }
        const auto at = [&](const std::string& name) {
            return std::find(order.begin(), order.end(), name) - order.begin();
        };
        if (at(stage) < at(resumed->stage)) {
            return Plan::Skip;
        }
        if (at(stage) == at(resumed->stage)) {
            return resumed->progressValue("done") ? Plan::Skip : Plan::Continue;
        }
        return Plan::Fresh;
    };
    // Safe points (between steps, at a stage's checks): blow-up check, then a checkpoint when
    // output.checkpoint_interval wall seconds or output.checkpoint_steps steps have passed. A
    // run that blows up stops with the cause and keeps its last good checkpoint.
    const HealthLimits limits;
    auto last_checkpoint = Clock::now();
    std::uint64_t last_checkpoint_step = solver.stepCount();
    // Coupled heat (below) keeps its books in every checkpoint, and heat.csv so far beside it.
    std::optional<CoupledHeat> coupled;
    auto checkpoint = [&](const std::string& stage,
                          std::vector<std::pair<std::string, double>> values) {
        if (coupled) {
            fs::create_directories(out / "heat");
            coupled->books().write(out / "heat" / "heat.csv");
            for (auto& value : coupled->checkpointValues()) {
                values.push_back(std::move(value));
            }
        }
        fs::create_directories(checkpoints);
        writeCheckpoint(checkpointPath(checkpoints, solver.stepCount()),
                        CheckpointHeader{stage, std::move(values), case_toml, ""}, solver);
        pruneCheckpoints(checkpoints, 2);
        last_checkpoint = Clock::now();
        last_checkpoint_step = solver.stepCount();
    };
    auto checkpoint_due = [&] {
        const std::uint64_t every = config.output.checkpoint_steps;
        return secondsSince(last_checkpoint) >= config.output.checkpoint_interval ||
               (every > 0 && solver.stepCount() - last_checkpoint_step >= every);
    };
    auto safe_point = [&](const std::string& stage,
                          std::vector<std::pair<std::string, double>> values) {
        checkHealth(solver, solver.walls(), limits);
        if (checkpoint_due()) {
            checkpoint(stage, std::move(values));
        }
    };

    Json study = Json::object();
    study["case"] = config.source.string();
    study["particles"] = bed.particles.localCount();
    study["dt"] = solver.dt();
    study["rayleigh_time"] = rayleighTime(bed.particles, bed.materials);
    study["threads"] = omp_get_max_threads();
    if (resumed) {
        study["resumed_at_stage"] = resumed->stage;
        study["resumed_at_time"] = solver.time();
    }
    if (config.heat && config.heat->coupled) {
        coupled.emplace(config, solver);
        solver.setAfterStep([&coupled] { coupled->afterStep(); });
        if (resumed) {
            // The books go on from the checkpoint's, with heat.csv as it was written beside it.
            const fs::path books = out / "heat" / "heat.csv";
            const bool have_table = fs::exists(books);
            if (!coupled->restore(*resumed, have_table ? readCsvTable(books)
                                                       : CsvTable(coupled->books().columns()))) {
                fmt::print(stderr,
                           "tdem: warning: the checkpoint holds no coupled heat books (an older "
                           "tdem wrote it); they start again at t = {:.6g} s\n",
                           solver.time());
            } else if (!have_table) {
                fmt::print(stderr,
                           "tdem: warning: {} is missing: the heat totals go on, its rows "
                           "before t = {:.6g} s are lost\n",
                           books.string(), solver.time());
            }
        }
    }

    if (config.settle && plan("settle") != Plan::Skip) {
        const auto start = Clock::now();
        StageOutput output(out / "settle", config.output.vtk);
        std::optional<SettleStart> from;
        if (plan("settle") == Plan::Continue) {
            from = SettleStart{
                resumed->progressValue("start_time").value_or(0.0),
                static_cast<std::uint64_t>(resumed->progressValue("start_step").value_or(0.0))};
        }
        const double dt = solver.dt();
        const SettleSettings settings{
            config.settle->max_time, config.settle->kinetic_energy_per_particle,
            config.settle->min_time,
            stepsFor(config.settle->check_interval, dt, config, "settle.check_interval")};
        const std::uint64_t frame_every =
            stepsFor(config.output.vtk_interval, dt, config, "output.vtk_interval");
        std::uint64_t last_frame = 0;
        const SettleResult result = settle(
            solver, settings, progress,
            [&](const SettleStart& began) {
                if (solver.stepCount() - last_frame >= frame_every) {
                    output.frame(bed.particles, solver.time());
                    last_frame = solver.stepCount();
                }
                safe_point("settle", {{"start_time", began.time},
                                      {"start_step", static_cast<double>(began.step)}});
            },
            from);
        output.frame(bed.particles, solver.time());
        Json summary = packingSummary(config, solver);
        summary["ended_by"] = result.endedBy();
        summary["settled"] = result.settled;
        summary["time"] = result.time;
        summary["steps"] = result.steps;
        summary["kinetic_energy_per_particle"] = result.kinetic_energy_per_particle;
        summary["wall_time_s"] = secondsSince(start);
        output.save(solver, summary);
        study["settle"] = summary;
        checkpoint("settle", {{"done", 1.0}});
    }

    if (config.simulate && plan("simulate") != Plan::Skip) {
        const auto start = Clock::now();
        StageOutput output(out / "simulate", config.output.vtk);
        const std::uint64_t steps =
            stepsFor(config.simulate->duration, solver.dt(), config, "simulate.duration");
        const std::uint64_t chunk = std::max<std::uint64_t>(1, steps / 100);
        const std::uint64_t first_step =
            plan("simulate") == Plan::Continue
                ? static_cast<std::uint64_t>(resumed->progressValue("start_step").value_or(0.0))
                : solver.stepCount();
        progress.start("simulate", config.simulate->duration);
        for (std::uint64_t done = solver.stepCount() - first_step; done < steps;) {
            const std::uint64_t now = std::min(chunk, steps - done);
            solver.run(now);
            done += now;
            progress.update(solver.time(), solver.stepCount(),
                            static_cast<double>(done) / static_cast<double>(steps));
            if (done < steps) {
                safe_point("simulate", {{"start_step", static_cast<double>(first_step)}});
            }
        }
        progress.finish(fmt::format("{} steps", steps));
        output.frame(bed.particles, solver.time());
        Json summary = packingSummary(config, solver);
        summary["time"] = solver.time();
        summary["kinetic_energy_per_particle"] =
            bed.particles.kineticEnergy() / static_cast<double>(bed.particles.localCount());
        summary["wall_time_s"] = secondsSince(start);
        output.save(solver, summary);
        study["simulate"] = summary;
        checkpoint("simulate", {{"done", 1.0}});
    }

    // Beds the heat stage works on: each compressed bed, else the bed as the DEM left it.
    struct SavedBed {
        std::string label;
        Particles particles;
        double plate_z;
    };
    std::vector<SavedBed> saved_beds;

    // The beds saved before a resumed checkpoint: on disk, their plate heights in the checkpoint.
    auto load_saved_beds = [&](std::size_t count) {
        for (std::size_t k = 0; k < count; ++k) {
            const std::string label = pressureLabel(config.compress->target_pressures[k]);
            const auto plate_z = resumed->progressValue(fmt::format("plate_z_{}", k));
            if (!plate_z) {
                throw Error(
                    fmt::format("--resume: the checkpoint has no plate height for bed {}", label));
            }
            saved_beds.push_back(
                {label, readParticleFile(out / "compress" / label / "state.csv").particles,
                 *plate_z});
        }
    };
    // Checkpoint values of the compression so far: the beds saved (their plate samples) and the
    // plate's first contact. The plate curve itself goes to plate.csv, written just before.
    auto compress_values = [](const CompressResult& so_far) {
        std::vector<std::pair<std::string, double>> values{
            {"touched", so_far.touched ? 1.0 : 0.0},
            {"first_contact_plate_z", so_far.first_contact_plate_z},
            {"start_time", so_far.start_time},
            {"targets_reached", static_cast<double>(so_far.targets.size())}};
        for (std::size_t k = 0; k < so_far.targets.size(); ++k) {
            const TargetReached& t = so_far.targets[k];
            values.emplace_back(fmt::format("plate_z_{}", k), t.plate.plate_z);
            values.emplace_back(fmt::format("time_{}", k), t.plate.time);
            values.emplace_back(fmt::format("force_{}", k), t.plate.force);
            values.emplace_back(fmt::format("pressure_{}", k), t.plate.pressure);
            values.emplace_back(fmt::format("height_decrease_{}", k), t.height_decrease);
        }
        return values;
    };
    auto write_plate_curve = [](const fs::path& file, const std::vector<PlateSample>& curve) {
        CsvTable plate({"time", "plate_z", "force", "pressure"});
        for (const PlateSample& s : curve) {
            plate.addRow({s.time, s.plate_z, s.force, s.pressure});
        }
        plate.write(file);
    };

    const bool heat_after = config.compress && config.heat && !config.heat->coupled;
    if (heat_after && plan("compress") == Plan::Skip) {
        load_saved_beds(
            static_cast<std::size_t>(resumed->progressValue("targets_reached").value_or(0.0)));
    }
    if (config.compress && plan("compress") != Plan::Skip) {
        const auto start = Clock::now();
        const CompressConfig& c = *config.compress;
        StageOutput output(out / "compress", config.output.vtk);
        CompressSettings settings;
        settings.plate_speed = c.plate_speed;
        settings.target_pressures = c.target_pressures;
        settings.relax_time = c.stop_at_targets ? c.relax_time : 0.0;
        settings.container_radius = config.container.radius;
        settings.start_gap = c.start_gap;
        settings.record_interval =
            stepsFor(c.record_interval, solver.dt(), config, "compress.record_interval");
        std::optional<CompressResult> so_far;
        if (plan("compress") == Plan::Continue) {
            // The stage as the checkpoint left it: its beds, and the plate curve up to its time.
            CompressResult state;
            state.touched = resumed->progressValue("touched").value_or(0.0) != 0.0;
            state.first_contact_plate_z =
                resumed->progressValue("first_contact_plate_z").value_or(0.0);
            state.start_time = resumed->progressValue("start_time").value_or(solver.time());
            const auto reached =
                static_cast<std::size_t>(resumed->progressValue("targets_reached").value_or(0.0));
            for (std::size_t k = 0; k < reached; ++k) {
                const auto value = [&](const char* name) {
                    return resumed->progressValue(fmt::format("{}_{}", name, k)).value_or(NAN);
                };
                state.targets.push_back(
                    {k,
                     c.target_pressures[k],
                     {value("time"), value("plate_z"), value("force"), value("pressure")},
                     value("height_decrease")});
            }
            const CsvTable curve = readCsvTable(output.dir() / "plate.csv");
            for (std::size_t r = 0; r < curve.rows() && curve.at(r, 0) <= solver.time(); ++r) {
                state.plate_curve.push_back(
                    {curve.at(r, 0), curve.at(r, 1), curve.at(r, 2), curve.at(r, 3)});
            }
            if (heat_after) {
                load_saved_beds(reached);
            }
            so_far = std::move(state);
        }
        auto stage_start = Clock::now();
        const CompressResult result = compress(
            solver, settings, progress,
            [&](const TargetReached& t) {
                StageOutput bed_output(output.dir() / pressureLabel(t.target_pressure), false);
                Json summary = packingSummary(config, solver);
                summary["target_pressure"] = t.target_pressure;
                summary["pressure"] = t.plate.pressure;
                summary["force"] = t.plate.force;
                summary["plate_z"] = t.plate.plate_z;
                summary["height_decrease"] = t.height_decrease;
                summary["time"] = t.plate.time;
                summary["wall_time_s"] = secondsSince(stage_start);
                stage_start = Clock::now();
                bed_output.save(solver, summary);
                output.frame(bed.particles, solver.time());
                if (heat_after) {
                    saved_beds.push_back(
                        {pressureLabel(t.target_pressure), bed.particles, t.plate.plate_z});
                }
            },
            [&](const CompressResult& state, bool target_saved) {
                checkHealth(solver, solver.walls(), limits);
                // A checkpoint after each saved bed but the last (the stage's own follows).
                const bool last = state.targets.size() == c.target_pressures.size();
                if ((target_saved && !last) || checkpoint_due()) {
                    write_plate_curve(output.dir() / "plate.csv", state.plate_curve);
                    checkpoint("compress", compress_values(state));
                }
            },
            std::move(so_far));
        write_plate_curve(output.dir() / "plate.csv", result.plate_curve);
        // The beds' summaries from their files, so a resumed stage lists them as a whole one.
        Json beds = Json::array();
        for (const TargetReached& t : result.targets) {
            beds.push(
                readJsonFile(output.dir() / pressureLabel(t.target_pressure) / "summary.json"));
        }
        Json summary = Json::object();
        summary["first_contact_plate_z"] = result.first_contact_plate_z;
        summary["beds"] = beds;
        summary["wall_time_s"] = secondsSince(start);
        writeJsonFile(output.dir() / "summary.json", summary);
        study["compress"] = summary;
        std::vector<std::pair<std::string, double>> values = compress_values(result);
        values.emplace_back("done", 1.0);
        checkpoint("compress", std::move(values));
    }

    if (coupled) {
        fs::create_directories(out / "heat");
        coupled->books().write(out / "heat" / "heat.csv");
        Json summary = coupled->summary();
        writeJsonFile(out / "heat" / "summary.json", summary);
        study["heat"] = summary;
    } else if (config.heat && plan("heat") != Plan::Skip) {
        const auto start = Clock::now();
        if (saved_beds.empty()) {
            double plate_z = plateHeight(bed.walls);
            if (!config.compress && !config.container.plate_z) {
                // No plate was placed: it rests on the highest sphere.
                plate_z = 0.0;
                for (std::size_t i = 0; i < bed.particles.localCount(); ++i) {
                    plate_z =
                        std::max(plate_z, bed.particles.position[i].z + bed.particles.radius[i]);
                }
            }
            saved_beds.push_back({"", bed.particles, plate_z});
        }
        // A checkpoint after each heated bed (the DEM state is unchanged; it records which beds
        // are done and the plate heights the remaining ones need); a resumed stage skips those.
        const auto beds_done = static_cast<std::size_t>(
            plan("heat") == Plan::Continue ? resumed->progressValue("beds_done").value_or(0.0)
                                           : 0.0);
        auto heat_values = [&](std::size_t done) {
            std::vector<std::pair<std::string, double>> values{
                {"targets_reached", static_cast<double>(saved_beds.size())},
                {"beds_done", static_cast<double>(done)}};
            for (std::size_t k = 0; k < saved_beds.size(); ++k) {
                values.emplace_back(fmt::format("plate_z_{}", k), saved_beds[k].plate_z);
            }
            return values;
        };
        Json heated = Json::array();
        for (std::size_t k = 0; k < saved_beds.size(); ++k) {
            SavedBed& saved = saved_beds[k];
            const fs::path dir = out / "heat" / saved.label;
            Json summary = k < beds_done ? readJsonFile(dir / "summary.json")
                                         : heatBed(config, std::move(saved.particles),
                                                   saved.plate_z, dir, progress);
            summary["bed"] = saved.label;
            heated.push(summary);
            if (k >= beds_done && k + 1 < saved_beds.size()) {
                checkpoint("heat", heat_values(k + 1));
            }
        }
        Json summary = Json::object();
        summary["beds"] = heated;
        summary["wall_time_s"] = secondsSince(start);
        study["heat"] = summary;
        std::vector<std::pair<std::string, double>> values = heat_values(saved_beds.size());
        values.emplace_back("done", 1.0);
        checkpoint("heat", std::move(values));
    }

    study["plate_z"] = plateHeight(bed.walls);
    study["wall_time_s"] = secondsSince(run_start);
    writeJsonFile(out / "summary.json", study);
    plotOutputs(out, options.quiet);
}

std::string describeCase(const CaseConfig& config) {
    const Material& m = config.material;
    std::string text;
    auto line = [&](std::string_view name, const std::string& value) {
        text += fmt::format("{:<34} {}\n", fmt::format("{}:", name), value);
    };
    line("case", config.source.string());
    double radius = config.particles.radius;
    std::size_t count = config.particles.count;
    if (config.particles.file) {
        const Particles p = readParticleFile(*config.particles.file).particles;
        count = p.size();
        radius = *std::min_element(p.radius.begin(), p.radius.end());
        line("particle file",
             fmt::format("{} ({} spheres)", config.particles.file->string(), count));
    }
    const double t_r = rayleighTime(m, radius);
    const double dt = mechanicalTimeStep(config.simulation, m, radius);
    line("Rayleigh time t_R", fmt::format("{:.4g} s (smallest sphere, R = {:.4g} m)", t_r, radius));
    line("mechanical dt", fmt::format("{:.4g} s = {:.3g} t_R{}", dt, dt / t_r,
                                      dt > 0.3 * t_r ? "  WARNING: above 0.3 t_R" : ""));
    if (config.container.type == ContainerType::Cylinder) {
        const double area = std::numbers::pi * config.container.radius * config.container.radius;
        const double volume = static_cast<double>(count) * sphereVolume(radius);
        line("expected bed height (phi = 0.60)", fmt::format("{:.4g} m", volume / (0.60 * area)));
        if (!config.particles.file) {
            line("insertion height",
                 fmt::format("{:.4g} m (container {:.4g} m)",
                             insertionHeight(count, radius, config.container.radius,
                                             config.particles.insertion_solid_fraction),
                             config.container.height));
        }
    }
    if (config.settle) {
        line("settle steps (at most)",
             fmt::format("{}", stepsFor(config.settle->max_time, dt, config, "settle.max_time")));
    }
    if (config.simulate) {
        line("simulate steps", fmt::format("{}", stepsFor(config.simulate->duration, dt, config,
                                                          "simulate.duration")));
    }
    if (config.compress) {
        // The plate travels about the height decrease, a few percent of the bed for these loads.
        line("compress steps per mm of plate travel",
             fmt::format("{}", stepsFor(1e-3 / config.compress->plate_speed, dt, config,
                                        "compress.plate_speed")));
    }
    text += config.heat ? describeConductanceLaw(config.heat->law) : std::string();
    return text;
}

} // namespace tdem
