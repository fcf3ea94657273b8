#include "tdem/workflow/Pipeline.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/io/AtomicFile.hpp"
#include "tdem/io/CaseFile.hpp"
#include "tdem/io/ParticleFile.hpp"
#include "tdem/parallel/DistributedDem.hpp"
#include "tdem/thermal/Radiation.hpp"
#include "tdem/workflow/Bed.hpp"
#include "tdem/workflow/HeatStage.hpp"
#include "tdem/workflow/Plots.hpp"
#include "tdem/workflow/stages/CompressStage.hpp"
#include "tdem/workflow/stages/HeatStage.hpp"
#include "tdem/workflow/stages/SettleStage.hpp"
#include "tdem/workflow/stages/SimulateStage.hpp"

#include <algorithm>
#include <chrono>
#include <fmt/format.h>
#include <limits>
#include <memory>
#include <numbers>
#include <omp.h>

namespace tdem {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// The case's stages, in the order they run. Each refuses, when built, a stage that could never
/// end, before anything is written.
std::vector<std::unique_ptr<Stage>> caseStages(const CaseConfig& config, double dt, int ranks) {
    if (ranks > 1 && config.heat && config.heat->coupled &&
        config.heat->solver != HeatSolverKind::Explicit) {
        throw Error({config.source.string(), 0, "heat.solver"},
                    fmt::format("{} MPI ranks: coupled heat (heat.coupled = true) runs distributed "
                                "with the explicit solver only, inside the DEM's contact pass; set "
                                "heat.solver = \"explicit\", or run the case on one rank "
                                "(without mpirun)",
                                ranks));
    }
    std::vector<std::unique_ptr<Stage>> stages;
    if (config.settle) {
        stages.push_back(std::make_unique<SettleStage>(config, dt));
    }
    if (config.simulate) {
        stages.push_back(std::make_unique<SimulateStage>(config, dt));
    }
    if (config.compress) {
        stages.push_back(std::make_unique<CompressStage>(config, dt));
    } else if (config.container.plate_on_bed) {
        stages.push_back(
            std::make_unique<CompressStage>(config, bedTopCompression(config.container), dt, true));
    }
    if (config.heat) {
        stages.push_back(std::make_unique<HeatStage>());
    }
    return stages;
}

/// With --resume: the index of the stage the checkpoint was written in. Stages before it are
/// skipped, and it too if it had finished.
std::size_t resumedStage(const std::vector<std::unique_ptr<Stage>>& stages,
                         const CheckpointHeader& resumed) {
    const auto at = std::find_if(stages.begin(), stages.end(),
                                 [&](const auto& stage) { return stage->name() == resumed.stage; });
    if (at == stages.end()) {
        throw Error(fmt::format("--resume: the checkpoint is from a stage '{}' this case does not "
                                "have; start afresh without --resume",
                                resumed.stage));
    }
    return static_cast<std::size_t>(at - stages.begin());
}

/// DIR/summary.json's header: the run's size, step and threads, and where it resumed.
Json runSummary(const RunContext& context, const CheckpointHeader* resumed) {
    Json study = Json::object();
    study["case"] = context.config.source.string();
    study["particles"] = context.bed.count; // the whole bed, any rank count
    study["dt"] = context.solver.dt();
    study["rayleigh_time"] = context.bed.rayleigh_time;
    study["threads"] = omp_get_max_threads();
    if (context.view.distributed()) {
        study["ranks"] = context.view.communicator().size();
    }
    if (resumed) {
        study["resumed_at_stage"] = resumed->stage;
        study["resumed_at_time"] = context.solver.time();
    }
    return study;
}

/// `tdem check`'s contact radius: which one, and whether the case chose it. A law run off its
/// paper's radius conducts sqrt(2) off, and a user who never wrote the key should see who chose.
std::string describeContactRadius(const HeatConfig& heat) {
    const ContactRadiusModel used = contactRadiusModelFor(heat.law, heat.contact_radius);
    const ContactRadiusModel own = contactRadiusModelFor(heat.law, std::nullopt);
    std::string origin = "the law's default";
    if (heat.contact_radius) {
        origin = used == own ? "heat.contact_radius, also the law's default"
                             : fmt::format("heat.contact_radius; the law's default is {}",
                                           contactRadiusModelName(own));
    }
    return fmt::format(
        "{}, a = {} ({})", contactRadiusModelName(used),
        used == ContactRadiusModel::geometric ? "sqrt(2 R* delta)" : "sqrt(R* delta)", origin);
}

/// A distributed run's decomposition: with coupled heat across gaps (a gas, radiation) the ghost
/// layers and slabs also cover the list's reach past the skin, the larger of the lens cutoff and
/// radiation's reach, times the largest radius (what DemSolver::enableConduction sets:
/// ContactConduction::listReach).
DecompositionSettings decompositionSettings(const CaseConfig& config, const Bed& bed) {
    DecompositionSettings settings;
    if (!config.heat || !config.heat->coupled) {
        return settings;
    }
    double reach = config.gas ? config.gas->properties.cutoff : 0.0;
    if (caseRadiation(config)) {
        reach = std::max(reach, RadiationExchange::reach);
    }
    const std::vector<double>& radius = bed.particles.radius;
    const double largest = radius.empty() ? 0.0 : *std::max_element(radius.begin(), radius.end());
    settings.list_reach = reach * largest;
    return settings;
}

} // namespace

void runCase(const CaseConfig& config, const RunOptions& options) {
    const auto run_start = Clock::now();
    const fs::path out = options.output_dir.empty() ? config.output.dir : options.output_dir;
    const int threads = options.threads > 0 ? options.threads : config.simulation.threads;
    if (threads > 0) {
        omp_set_num_threads(threads);
    }
    const Communicator world;
    Progress progress(options.quiet || world.rank() != 0);
    // Every rank makes the same whole bed (insertion does not depend on the rank count); under
    // MPI each then takes its share.
    Bed bed = makeBed(config);
    // The whole bed's serial solver: a serial run steps it; under MPI it only restores a
    // checkpoint, and lives only until each rank has taken its share. A distributed run lists
    // and forces no whole bed: afresh it makes no serial solver (each rank takes its share by
    // id, whatever the whole bed's order), and on --resume one without the first list and
    // force pass, which the checkpoint's replace. (Made in place: a DemSolver is not moved.)
    std::unique_ptr<DemSolver> serial;
    if (world.size() == 1) {
        serial.reset(new DemSolver(makeSolver(config, bed, world.size())));
    } else if (options.resume) {
        serial = std::make_unique<DemSolver>(bed.particles, bed.walls, bed.materials,
                                             solverSettings(config, bed, world.size()),
                                             DemSolver::ForRestore{});
    }
    const DemSettings settings =
        serial ? serial->settings() : solverSettings(config, bed, world.size());
    const std::vector<std::unique_ptr<Stage>> stages =
        caseStages(config, settings.dt, world.size());
    const std::string case_toml = toToml(config);
    Checkpointer checkpointer(out / "checkpoints", case_toml, config.output);
    std::optional<CheckpointHeader> resumed;
    if (options.resume) {
        resumed = checkpointer.resume(*serial);
    }
    std::unique_ptr<DistributedDem> distributed;
    if (world.size() > 1) {
        // DistributedDem resolves zero skins from the whole bed's smallest radius, as the serial
        // solver does.
        distributed = std::make_unique<DistributedDem>(
            bed.particles, serial ? serial->walls() : bed.walls, bed.materials, settings,
            std::nullopt, decompositionSettings(config, bed));
        if (resumed) {
            distributed->adopt(*serial);
        }
    }
    DemSolver& solver = distributed ? distributed->solver() : *serial;
    BedView view = distributed ? BedView(*distributed) : BedView(*serial);
    checkpointer.runOn(solver, view);
    const BedFacts facts = factsOf(bed);
    if (distributed) {
        // Each rank steps its share: neither the serial solver nor the whole bed it stepped in
        // place (a serial run's solver works on `bed` itself) is kept.
        serial.reset();
        bed.particles = Particles{};
    }
    view.onWriter([&] {
        fs::create_directories(out);
        writeFileAtomic(out / "case.toml", case_toml);
    });

    RunContext context{config, out, facts, solver, progress, checkpointer, view, {}, {}};
    const CheckpointHeader* from = resumed ? &*resumed : nullptr;
    for (const auto& stage : stages) {
        stage->prepare(context, from);
    }
    Json study = runSummary(context, from);
    const std::size_t first = resumed ? resumedStage(stages, *resumed) : 0;
    for (std::size_t k = 0; k < stages.size(); ++k) {
        Stage& stage = *stages[k];
        const bool finished = resumed && (k < first || stageFinished(*resumed));
        if (k < first || (k == first && finished)) {
            stage.skip(context, *resumed);
            continue;
        }
        study[std::string(stage.name())] = stage.run(context, k == first ? from : nullptr);
    }
    study["plate_z"] = plateHeight(solver.walls());
    study["wall_time_s"] = secondsSince(run_start);
    view.onWriter([&] {
        writeJsonFile(out / "summary.json", study);
        if (config.output.plots && !options.no_plots) {
            plotOutputs(out, options.quiet);
        }
    });
}

namespace {

/// The smallest Rayleigh time of a random bed: its smallest radius in the slowest-waved of the
/// materials it is made of.
double smallestRayleighTime(const CaseConfig& config, double smallest_radius) {
    const std::vector<Material> spheres = sphereMaterials(config);
    const std::vector<std::string> names = sphereMaterialNames(config);
    if (config.particles.mixture.names.empty()) {
        return rayleighTime(spheres.front(), smallest_radius);
    }
    double t = std::numeric_limits<double>::infinity();
    for (const std::string& name : config.particles.mixture.names) {
        const auto k =
            static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
        t = std::min(t, rayleighTime(spheres.at(k), smallest_radius));
    }
    return t;
}

/// `tdem check`'s lines on a random bed's size distribution and materials; none for one size of
/// [material].
std::string describeBedComposition(const CaseConfig& config, const SizeMoments& sizes) {
    const ParticlesConfig& p = config.particles;
    const SizeDistribution& d = p.size;
    std::string text;
    auto line = [&](std::string_view name, const std::string& value) {
        text += fmt::format("{:<34} {}\n", fmt::format("{}:", name), value);
    };
    if (d.kind == SizeDistributionKind::Discrete) {
        const std::vector<double> by_number = numberFractions(d);
        std::vector<std::string> parts;
        for (std::size_t k = 0; k < d.radii.size(); ++k) {
            parts.push_back(
                fmt::format("R = {:.4g} m: {:.4g} % by {}, {:.4g} % by number", d.radii[k],
                            100.0 * d.fractions[k],
                            d.fractions_by == FractionBasis::Volume ? "volume" : "number",
                            100.0 * by_number[k]));
        }
        line("size distribution", fmt::format("discrete; {}", fmt::join(parts, "; ")));
    } else if (d.kind != SizeDistributionKind::Mono) {
        line("size distribution",
             fmt::format("{} by number, mean {:.4g} m, standard deviation {:.4g} m, truncated "
                         "to [{:.4g}, {:.4g}] m (keeps {:.4g} % of the draws)",
                         d.kind == SizeDistributionKind::Normal ? "normal" : "log-normal",
                         d.mean_radius, d.radius_std, d.min_radius, d.max_radius,
                         100.0 * sizes.acceptance));
    }
    if (d.kind != SizeDistributionKind::Mono) {
        line("expected mean radius",
             fmt::format("{:.6g} m by number (mean sphere volume {:.4g} m^3, radii {:.4g} to "
                         "{:.4g} m)",
                         sizes.mean_radius, sizes.mean_volume, sizes.smallest, sizes.largest));
    }
    if (!p.mixture.names.empty()) {
        std::vector<std::string> parts;
        for (std::size_t k = 0; k < p.mixture.names.size(); ++k) {
            parts.push_back(
                fmt::format("{} {:.4g} %", p.mixture.names[k], 100.0 * p.mixture.fractions[k]));
        }
        line("sphere materials (by number)", fmt::format("{}", fmt::join(parts, ", ")));
    }
    return text;
}

std::string describeCurve(const TemperatureCurve& curve, double reference_value,
                          std::string_view unit) {
    if (curve.isTable()) {
        std::vector<std::string> points;
        for (std::size_t k = 0; k < curve.temperature.size(); ++k) {
            points.push_back(fmt::format("{:g} K: {:.4g}", curve.temperature[k], curve.value[k]));
        }
        return fmt::format("table {} {} (linear between, the end values outside); {:.4g} at the "
                           "reference temperature",
                           fmt::join(points, ", "), unit, reference_value);
    }
    std::vector<std::string> terms;
    for (std::size_t n = 0; n < curve.coefficients.size(); ++n) {
        terms.push_back(n == 0   ? fmt::format("{:.6g}", curve.coefficients[n])
                        : n == 1 ? fmt::format("{:.6g} T", curve.coefficients[n])
                                 : fmt::format("{:.6g} T^{}", curve.coefficients[n], n));
    }
    return fmt::format("polynomial {} {} (T in K); {:.4g} at the reference temperature",
                       fmt::join(terms, " + "), unit, reference_value);
}

/// The spheres' temperature-dependent properties, one line each ("" when all are constant).
std::string describeTemperatureCurves(const CaseConfig& config) {
    std::string text;
    const std::vector<Material> materials = sphereMaterials(config);
    const std::vector<std::string> names = sphereMaterialNames(config);
    for (std::size_t k = 0; k < materials.size(); ++k) {
        const Material& m = materials[k];
        if (m.conductivity_curve.varies()) {
            text += fmt::format("{:<34} {}\n", fmt::format("conductivity ({}):", names[k]),
                                describeCurve(m.conductivity_curve, m.conductivity, "W/m/K"));
        }
        if (m.heat_capacity_curve.varies()) {
            text += fmt::format("{:<34} {}\n", fmt::format("heat_capacity ({}):", names[k]),
                                describeCurve(m.heat_capacity_curve, m.heat_capacity, "J/kg/K"));
        }
    }
    return text;
}

} // namespace

std::string describeCase(const CaseConfig& config) {
    const Material& m = config.material;
    std::string text;
    auto line = [&](std::string_view name, const std::string& value) {
        text += fmt::format("{:<34} {}\n", fmt::format("{}:", name), value);
    };
    line("case", config.source.string());
    const SizeMoments sizes = particleSizes(config.particles);
    double radius = sizes.smallest;
    std::size_t count = config.particles.count;
    double t_r = 0.0;
    if (config.particles.file) {
        const Particles p = readParticleFile(*config.particles.file, sphereMaterialNames(config),
                                             typeMaterials(config))
                                .particles;
        count = p.size();
        radius = *std::min_element(p.radius.begin(), p.radius.end());
        line("particle file",
             fmt::format("{} ({} spheres)", config.particles.file->string(), count));
        t_r = rayleighTime(p, sphereMaterials(config));
    } else {
        text += describeBedComposition(config, sizes);
        t_r = smallestRayleighTime(config, sizes.smallest);
    }
    const double dt = config.simulation.dt.value_or(config.simulation.dt_fraction * t_r);
    line("Rayleigh time t_R", fmt::format("{:.4g} s (smallest sphere, R = {:.4g} m)", t_r, radius));
    line("mechanical dt", fmt::format("{:.4g} s = {:.3g} t_R{}", dt, dt / t_r,
                                      dt > 0.3 * t_r ? "  WARNING: above 0.3 t_R" : ""));
    if (config.container.type == ContainerType::Cylinder) {
        const double area = std::numbers::pi * config.container.radius * config.container.radius;
        const double volume = static_cast<double>(count) *
                              (config.particles.file ? sphereVolume(radius) : sizes.mean_volume);
        line("expected bed height (phi = 0.60)", fmt::format("{:.4g} m", volume / (0.60 * area)));
        if (!config.particles.file) {
            line("insertion height",
                 fmt::format("{:.4g} m (container {:.4g} m)",
                             insertionHeight(config.particles, config.container.radius),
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
    if (config.container.type == ContainerType::Cylinder) {
        std::string friction;
        for (std::size_t w = 0; w < kContainerWalls.size(); ++w) {
            friction += fmt::format("{}{} {:.3g}", w ? ", " : "", kContainerWalls[w],
                                    std::min(m.friction, wallMaterial(config, w).friction));
        }
        line("sphere-wall friction", friction);
    }
    if (config.compress) {
        // The plate travels about the height decrease, a few percent of the bed for these loads.
        line("compress steps per mm of plate travel",
             fmt::format("{}", stepsFor(1e-3 / config.compress->plate_speed, dt, config,
                                        "compress.plate_speed")));
        line("plate approach (before contact)",
             fmt::format("{:.4g} m/s{}", approachSpeed(*config.compress),
                         config.compress->approach_speed ? "" : " (10 x plate_speed)"));
    }
    if (config.heat) {
        text += describeConductanceLaw(config.heat->law);
        line("contact radius", describeContactRadius(*config.heat));
        const HeatConfig& heat = *config.heat;
        text += describeTemperatureCurves(config);
        if (heat.solver != HeatSolverKind::Steady && !heat.coupled) {
            line("heat duration",
                 heat.until_steady
                     ? fmt::format("until steady: the mid-height probe within {:g} of its steady "
                                   "value, at most {:g} s",
                                   heat.steady_tolerance, heat.max_duration)
                     : fmt::format("{:g} s", heat.duration));
        }
    }
    if (config.gas) {
        const GasGap& gas = config.gas->properties;
        line("gas-gap conduction",
             fmt::format("{} at {:.4g} Pa: mean free path {:.3g} m, rarefaction length M {:.3g} "
                         "m, lens cutoff {:.3g} of the smaller radius",
                         config.gas->name, gas.pressure, meanFreePath(gas), rarefactionLength(gas),
                         gas.cutoff));
    }
    return text;
}

} // namespace tdem
