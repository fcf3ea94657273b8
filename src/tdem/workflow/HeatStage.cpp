#include "tdem/workflow/HeatStage.hpp"

#include "tdem/analysis/AffineConductivity.hpp"
#include "tdem/analysis/BulkRegion.hpp"
#include "tdem/analysis/CharacteristicTime.hpp"
#include "tdem/analysis/ContactStatistics.hpp"
#include "tdem/analysis/GammaFit.hpp"
#include "tdem/analysis/HeightBinning.hpp"
#include "tdem/analysis/SlabSolution.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/geometry/Wall.hpp"
#include "tdem/io/Csv.hpp"
#include "tdem/io/ParticleFile.hpp"
#include "tdem/neighbor/ContactSearch.hpp"
#include "tdem/parallel/Communicator.hpp"
#include "tdem/parallel/DistributedHeat.hpp"
#include "tdem/solver/HeatBalance.hpp"
#include "tdem/solver/HeatSolver.hpp"
#include "tdem/solver/HeatStability.hpp"
#include "tdem/solver/HeatSteady.hpp"
#include "tdem/thermal/ConductanceGraph.hpp"
#include "tdem/thermal/WallPath.hpp"
#include "tdem/workflow/HeatFrames.hpp"
#include "tdem/workflow/HeatShare.hpp"
#include "tdem/workflow/StopSignal.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/core.h>
#include <functional>
#include <memory>
#include <numbers>

namespace tdem {
namespace {

/// Temperatures of the mid-height probe: one bin of a profile bin's width centred on L/2.
HeightBins probeBin(double length, int bins) {
    const double half_width = 0.5 * length / std::max(bins, 1);
    return {0.5 * length - half_width, 0.5 * length + half_width, 1};
}

} // namespace

HeatSettings heatSettings(const HeatConfig& heat) {
    HeatSettings settings;
    settings.conductance.law = heat.law;
    settings.conductance.contact_radius = heat.contact_radius;
    settings.method = heat.solver == HeatSolverKind::Explicit        ? HeatMethod::explicit_euler
                      : heat.scheme == ImplicitScheme::CrankNicolson ? HeatMethod::crank_nicolson
                                                                     : HeatMethod::backward_euler;
    return settings;
}

std::optional<RadiationExchange> caseRadiation(const CaseConfig& config) {
    const double wall_emissivity = config.wall_material.value_or(config.material).emissivity;
    const std::vector<Material> spheres = sphereMaterials(config);
    const bool spheres_radiate = std::any_of(spheres.begin(), spheres.end(),
                                             [](const Material& m) { return m.emissivity > 0.0; });
    if (!spheres_radiate && !(wall_emissivity > 0.0)) {
        return std::nullopt;
    }
    RadiationExchange radiation;
    radiation.temperature = 0.5 * (config.heat->bottom_temperature + config.heat->top_temperature);
    radiation.wall_emissivity = wall_emissivity;
    return radiation;
}

namespace {

/// What the transient run of a bed needs of its static set-up.
struct TransientInputs {
    const CaseConfig& config;
    const HeatSettings& settings;
    ConductanceGraph& graph; ///< re-evaluated each step when a conductivity depends on T
    const HeightBins& bins;
    const BinWeights& weights;       ///< the profile's bins
    const BinWeights& probe_weights; ///< the mid-height probe's bin
    const std::vector<double>& solid_fraction;
    const std::vector<double>& profile_times; ///< the case's, or steadyProfileTimes
    double length;                            ///< bed height, floor to plate [m]
    std::size_t bottom;                       ///< the floor's wall index
    std::size_t top;                          ///< the plate's
    double probe_steady;                      ///< the probe's steady temperature [K]
    DistributedHeat* distributed;             ///< under MPI (several ranks), else null
    HeatFrames& frames;                       ///< at t = 0, the profile times and the end
};

/// What march() steps the bed with: HeatSolver on the whole network (one rank), or the
/// distributed network, each rank its share; `mine` the particles it moves (HeatShare.hpp).
struct HeatStepper {
    std::function<std::size_t(double duration, double max_dt)> advance;
    std::function<HeatBalance()> balance;
    const Particles* mine = nullptr;
    /// The own particles' temperatures.
    std::span<const double> temperature() const {
        return {mine->temperature.data(), mine->localCount()};
    }
};

/// Output goes from rank 0 only (every rank holds the same records and sums).
bool writesOutput() {
    return Communicator().rank() == 0;
}

/// The temperatures recorded while the bed heats.
struct HeatRecords {
    std::vector<double> probe_times{0.0};
    std::vector<double> probe_values;
    std::vector<double> profile_times;
    std::vector<double> profile_values; ///< bins.count per profile time
    CsvTable books{{"time", "stored_heat", "heat_flow_bottom", "heat_flow_top", "wall_heat_in"}};
    std::uint64_t steps = 0;
    double stored_start = 0.0;
    double end_time = 0.0;        ///< the simulated time the run stopped at [s]
    bool steady_reached = false;  ///< until_steady: the probe came within the tolerance
    double steady_distance = 1.0; ///< |T_probe - T_steady| / |T_steady - T_init| at the end
};

/// The probe's distance to its steady value relative to where it started (1 at t = 0).
double steadyDistance(const TransientInputs& in, double probe) {
    const double span = in.probe_steady - in.config.heat->initial_temperature;
    return span != 0.0 ? std::abs(probe - in.probe_steady) / std::abs(span) : 0.0;
}

/// The stage's share done: simulated time over the duration, or, until steady, the log of the
/// probe's distance against the log of the tolerance (the distance decays exponentially).
double heatFraction(const HeatConfig& heat, double now, double distance) {
    if (!heat.until_steady) {
        return now / heat.duration;
    }
    const double by_distance =
        distance > 0.0 ? std::log(distance) / std::log(heat.steady_tolerance) : 1.0;
    return std::clamp(std::max(by_distance, now / heat.max_duration), 0.0, 1.0);
}

/// Integrates from event to event (profile times, probe times, the end), recording the probe,
/// the profiles and the heat books at each. Until steady, the end is the first probe time past
/// the last profile time at which the probe is within the tolerance, or max_duration.
HeatRecords march(const TransientInputs& in, const HeatStepper& solver, Progress& progress) {
    const HeatConfig& heat = *in.config.heat;
    const std::vector<double>& profile_times = in.profile_times;
    const double end = heat.until_steady ? heat.max_duration : heat.duration;
    HeatRecords records;
    const Particles& mine = *solver.mine;
    records.probe_values.push_back(
        bedBinTemperature(in.probe_weights, mine, solver.temperature())[0]);
    records.stored_start = bedStoredHeat(mine);
    records.books.addRow({0.0, records.stored_start, 0.0, 0.0, 0.0});
    in.frames.write(mine, solver.temperature(), 0.0);
    double now = 0.0;
    double next_probe = heat.probe_interval;
    std::size_t next_profile = 0;
    progress.start("heat", end);
    while (true) {
        double event = std::min(next_probe, end);
        const bool profile_due =
            next_profile < profile_times.size() && profile_times[next_profile] <= event;
        if (profile_due) {
            event = profile_times[next_profile++];
        }
        if (event == next_probe) {
            next_probe += heat.probe_interval;
        }
        if (event > now) {
            records.steps += solver.advance(event - now, heat.dt);
            now = event;
        }
        const HeatBalance balance = solver.balance();
        records.books.addRow({now, bedStoredHeat(mine), balance.wall_heat_flow[in.bottom],
                              balance.wall_heat_flow[in.top], balance.wallHeatIn()});
        records.probe_times.push_back(now);
        records.probe_values.push_back(
            bedBinTemperature(in.probe_weights, mine, solver.temperature())[0]);
        if (profile_due) {
            const std::vector<double> t_bins =
                bedBinTemperature(in.weights, mine, solver.temperature());
            records.profile_times.push_back(now);
            records.profile_values.insert(records.profile_values.end(), t_bins.begin(),
                                          t_bins.end());
            in.frames.write(mine, solver.temperature(), now);
        }
        records.steady_distance = steadyDistance(in, records.probe_values.back());
        records.steady_reached = records.steady_distance <= heat.steady_tolerance;
        progress.update(now, records.steps, heatFraction(heat, now, records.steady_distance));
        // A bed's heating keeps no checkpoint: a stop signal ends it here, unfinished.
        stopIfRequested(fmt::format("heat (t = {:.6g} s of {:.6g} s)", now, end));
        const bool profiles_done = next_profile == profile_times.size();
        if (now >= end || (heat.until_steady && records.steady_reached && profiles_done)) {
            break;
        }
    }
    records.end_time = now;
    in.frames.write(mine, solver.temperature(), now);
    progress.finish(fmt::format("{} heat steps", records.steps));
    return records;
}

/// tau's extrapolated tail above this share makes it an estimate, not a measurement.
constexpr double kTauTailLimit = 0.01;

/// A warning in the summary (tau_tail_warning) and on stderr when tau's tail exceeds 1 %, or when
/// the run ends too far from steady for the tail to be measured (a decay slower than the record
/// adds no tail, so its fraction reads 0): a distance d to steady leaves a tail of about
/// (8 / pi^2) d (docs/models.md, "Running to steady state").
void noteLongTail(const CharacteristicTime& tau, double end_time, double steady_distance,
                  const std::filesystem::path& dir, Json& summary) {
    constexpr double tail_per_distance = 8.0 / (std::numbers::pi * std::numbers::pi);
    const double tail = std::max(tau.tail_fraction, tail_per_distance * steady_distance);
    if (!(tail > kTauTailLimit)) {
        return;
    }
    const std::string text = fmt::format(
        "{:.3g} % of tau = {:.6g} s is extrapolated beyond the run's {:.6g} s (more than {:g} %; "
        "the mid-height probe ends {:.3g} % of its initial distance from steady): run longer, or "
        "set heat.duration = \"steady\"",
        100.0 * tail, tau.tau, end_time, 100.0 * kTauTailLimit, 100.0 * steady_distance);
    summary["tau_tail_warning"] = text;
    if (!writesOutput()) {
        return;
    }
    fmt::print(stderr, "tdem: warning: {}: {}\n", dir.string(), text);
}

/// Where the run ended: its duration, the probe's distance to steady, and until steady whether
/// it got there (a warning on stderr when max_duration came first).
void noteEnd(const HeatConfig& heat, const HeatRecords& r, const std::filesystem::path& dir,
             Json& summary) {
    summary["duration"] = r.end_time;
    summary["steady_distance"] = r.steady_distance;
    if (!heat.until_steady) {
        return;
    }
    summary["steady_tolerance"] = heat.steady_tolerance;
    summary["steady_reached"] = r.steady_reached;
    if (!r.steady_reached && writesOutput()) {
        fmt::print(stderr,
                   "tdem: warning: {}: heat.max_duration = {:.6g} s reached before the mid-height "
                   "probe was steady (its distance to the steady value is {:.3g} of the initial "
                   "one, heat.steady_tolerance = {:.3g}); raise heat.max_duration\n",
                   dir.string(), heat.max_duration, r.steady_distance, heat.steady_tolerance);
    }
}

/// Heats the bed in time: the records, gamma from all profiles, the analytic columns with the
/// fitted diffusivity, tau from the probe; profile.csv, probe.csv and heat.csv into `dir`.
void runTransient(const TransientInputs& in, Particles& bed, const std::filesystem::path& dir,
                  Progress& progress, Json& summary) {
    const HeatConfig& heat = *in.config.heat;
    const HeightBins& bins = in.bins;
    HeatSolver solver(in.settings);
    HeatStepper stepper;
    if (in.distributed) {
        stepper.advance = [&in](double duration, double max_dt) {
            return in.distributed->advance(duration, max_dt);
        };
        stepper.balance = [&in] { return in.distributed->balance(); };
        stepper.mine = &in.distributed->particles();
    } else {
        stepper.advance = [&](double duration, double max_dt) {
            return solver.advance(bed, in.graph, duration, max_dt);
        };
        stepper.balance = [&solver] { return solver.balance(); };
        stepper.mine = &bed;
    }
    const HeatRecords r = march(in, stepper, progress);
    const Slab1D slab{in.length, heat.bottom_temperature, heat.top_temperature,
                      heat.initial_temperature};
    std::vector<double> heights(bins.count);
    for (std::size_t k = 0; k < bins.count; ++k) {
        heights[k] = bins.centre(k);
    }
    double diffusivity = 0.0;
    if (!r.profile_times.empty()) {
        const GammaFit fit =
            fitGamma(slab, in.config.material, r.profile_times, heights, r.profile_values);
        diffusivity = fit.diffusivity;
        summary["gamma"] = fit.gamma;
        summary["gamma_std_error"] = fit.gamma_std_error;
        summary["gamma_rms_residual"] = fit.rms_residual;
        summary["alpha"] = fit.diffusivity;
    }
    const auto analytic = [&](double z, double t) {
        return diffusivity > 0.0 ? slabTemperature(slab, diffusivity, z, t) : std::nan("");
    };
    CsvTable profile({"time", "z", "temperature", "solid_fraction", "analytic"});
    for (std::size_t p = 0; p < r.profile_times.size(); ++p) {
        for (std::size_t k = 0; k < bins.count; ++k) {
            profile.addRow({r.profile_times[p], heights[k], r.profile_values[p * bins.count + k],
                            in.solid_fraction[k], analytic(heights[k], r.profile_times[p])});
        }
    }
    CsvTable probe({"time", "temperature", "analytic"});
    for (std::size_t p = 0; p < r.probe_times.size(); ++p) {
        probe.addRow(
            {r.probe_times[p], r.probe_values[p], analytic(0.5 * in.length, r.probe_times[p])});
    }
    const double delta_t = heat.bottom_temperature - heat.top_temperature;
    if (std::abs(in.probe_steady - heat.initial_temperature) > 1e-9 * std::abs(delta_t)) {
        const CharacteristicTime tau = characteristicTime(
            r.probe_times, r.probe_values, in.probe_steady, heat.initial_temperature);
        summary["tau"] = tau.tau;
        summary["tau_tail_fraction"] = tau.tail_fraction;
        noteLongTail(tau, r.end_time, r.steady_distance, dir, summary);
    } else {
        // Mid-height never moves: tau is 0/0 (docs/models.md, "Analysis").
        summary["tau"] = Json();
    }
    if (writesOutput()) {
        profile.write(dir / "profile.csv");
        probe.write(dir / "probe.csv");
        r.books.write(dir / "heat.csv");
    }
    const HeatBalance balance = stepper.balance();
    noteEnd(heat, r, dir, summary);
    summary["dt"] = heat.dt;
    summary["steps"] = r.steps;
    summary["heat_flow_bottom"] = balance.wall_heat_flow[in.bottom];
    summary["heat_flow_top"] = balance.wall_heat_flow[in.top];
    summary["stored_heat_change"] = bedStoredHeat(*stepper.mine) - r.stored_start;
    summary["wall_heat_in"] = balance.wallHeatIn();
    summary["source_heat_in"] = balance.source_heat_in;
}

/// The material most of the bed's spheres have (the first of equals): the affine estimate is for
/// beds of one material, and a mixed bed is compared as if all had this one.
const Material& commonMaterial(const Particles& mine, std::span<const Material> materials) {
    const std::vector<std::size_t> counts = bedMaterialCounts(mine, materials.size());
    return materials[static_cast<std::size_t>(std::max_element(counts.begin(), counts.end()) -
                                              counts.begin())];
}

/// The contacts the summary counts: this rank's pairs and its particles' wall contacts.
struct StageContacts {
    const PairContacts& pairs;
    const WallContacts& walls;
};

/// The bed's kappa_eff against its affine estimate (analysis/AffineConductivity.hpp) from the bulk
/// solid fraction and coordination (2R from every wall) and the plate's pressure; nothing when the
/// bulk is empty or the plate presses on nothing. Sums over the whole bed (HeatShare.hpp).
void compareWithAffine(const CaseConfig& config, const Particles& mine,
                       std::span<const Material> materials, const StageContacts& contacts,
                       std::size_t plate, double plate_z, Json& summary) {
    const double max_radius =
        std::max(0.0, bedMax(mine, [&](std::size_t i) { return mine.radius[i]; }));
    const double radius_sum = bedSum(mine, [&](std::size_t i) { return mine.radius[i]; });
    const std::size_t count = bedCount(mine);
    const BulkRegion bulk{0.0, plate_z, 0.0, 0.0, config.container.radius, 2.0 * max_radius};
    const double area = std::numbers::pi * config.container.radius * config.container.radius;
    const double pressure =
        bedWallElasticForce(mine, materials, materials.back(), contacts.walls, plate) / area;
    if (bulk.volume() <= 0.0 || !(pressure > 0.0) || count == 0) {
        return;
    }
    const double phi = bedBulkSolidFraction(mine, bulk);
    const double coordination = bedMeanCoordination(mine, contacts.pairs, bulk);
    summary["plate_pressure"] = pressure;
    summary["bulk_solid_fraction"] = phi;
    summary["bulk_coordination"] = coordination;
    const Material& common = commonMaterial(mine, materials);
    if (!(phi > 0.0 && coordination > 0.0)) {
        return;
    }
    const HeatConfig& heat = *config.heat;
    const AffineEstimate affine =
        affineConductivity(phi, coordination, pressure, radius_sum / static_cast<double>(count),
                           common, heat.law, contactRadiusModelFor(heat.law, heat.contact_radius));
    summary["affine_mean_force"] = affine.mean_force;
    summary["kappa_affine"] = affine.kappa;
    summary["kappa_affine_ratio"] = summary.number("kappa_eff") / affine.kappa;
}

/// tau of a continuous slab with the bed's heat capacity and kappa_eff, L^2 rho c phi / (8
/// kappa_eff) = L C_bed / (8 A kappa_eff), into the summary (tau_estimate): known before the run,
/// what the profile times of an until_steady case follow. NaN without a kappa_eff > 0.
double estimatedTau(const Particles& mine, double length, double area, Json& summary) {
    const double capacity = bedSum(mine, [&](std::size_t i) { return mine.heatCapacityOf(i); });
    const double kappa_eff = summary.number("kappa_eff");
    if (!(kappa_eff > 0.0)) {
        return std::nan("");
    }
    const double tau = length * capacity / (8.0 * area * kappa_eff);
    summary["tau_estimate"] = tau;
    return tau;
}

/// Refuses a bed with no chain of contacts from the floor to the plate: its steady heat flow is
/// 0, so kappa_eff, gamma and tau would be round-off (a plate set above an imported bed, touching
/// one loose sphere, gave kappa_eff = -1.2e-13 W/m/K and no word). Every rank throws alike.
void requireWallPath(const CaseConfig& config, const WallPath& path, const Particles& mine,
                     double plate_z, const std::filesystem::path& dir) {
    const double bed_top =
        bedMax(mine, [&](std::size_t i) { return mine.position[i].z + mine.radius[i]; });
    if (path.exists()) {
        return;
    }
    throw Error(
        ErrorContext{config.source.string(), 0, ""},
        fmt::format("heat stage ({}): no conducting path between the bottom wall and the plate at "
                    "z = {:.6g} m: spheres touching the bottom wall: {}, touching the plate: {}, "
                    "connected to both through contacts: {}; so no heat can flow from one to the "
                    "other (kappa_eff would be 0). Put the plate on the bed: compress the bed "
                    "first (a [compress] section), or set container.plate_z = \"bed_top\" (a "
                    "short compression seats the plate on the bed), or, for an imported bed, "
                    "container.plate_z a little below its top (the highest sphere reaches z = "
                    "{:.6g} m)",
                    (dir.has_filename() ? dir : dir.parent_path()).string(), plate_z,
                    path.touching_first, path.touching_second, path.connected,
                    std::max(0.0, bed_top)));
}

/// The bed's network: on one rank the whole graph (and its contacts), on several each rank's
/// share (DistributedHeat, from the shares the ranks were given), those then freed.
struct StageNetwork {
    PairContacts pairs;
    WallContacts wall_contacts;
    ConductanceGraph graph;
    std::unique_ptr<DistributedHeat> distributed;

    /// The particles this rank heats (HeatShare.hpp).
    const Particles& mine(const Particles& bed) const {
        return distributed ? distributed->particles() : bed;
    }
    StageContacts contacts() const {
        return distributed ? StageContacts{distributed->pairs(), distributed->wallContacts()}
                           : StageContacts{pairs, wall_contacts};
    }
};

StageNetwork stageNetwork(Particles& bed, const std::vector<Material>& materials,
                          const Walls& walls, const std::vector<WallThermalCondition>& conditions,
                          const HeatSettings& settings) {
    StageNetwork network;
    // With a gas or radiation the links reach past contact; in vacuum they are the touching ones.
    const double reach = linkReach(settings.conductance);
    if (Communicator().size() > 1) {
        network.distributed =
            std::make_unique<DistributedHeat>(bed, materials, walls, conditions, settings, reach);
        bed = Particles(); // each rank keeps its owned particles (and ghosts) alone from here
        return network;
    }
    findContacts(bed, walls, network.pairs, network.wall_contacts, reach);
    network.graph.build(bed, materials, network.pairs, network.wall_contacts, conditions,
                        settings.conductance);
    return network;
}

/// The steady network's solve: the heat flows, and the steady temperatures of the own particles.
SteadyState solveStageSteady(StageNetwork& network, const Particles& bed,
                             std::vector<double>& temperature) {
    if (network.distributed) {
        return network.distributed->solveSteady(temperature);
    }
    Particles steady_bed = bed;
    SteadyState steady = solveSteadyState(steady_bed, network.graph);
    temperature = std::move(steady_bed.temperature);
    return steady;
}

/// The counts and the steady solve's results of the summary.
void summariseNetwork(const CaseConfig& config, const HeatSettings& settings,
                      const StageNetwork& network, const Particles& mine, Json& summary) {
    const HeatConfig& heat = *config.heat;
    summary["model"] = conductanceLawName(settings.conductance.law);
    summary["contact_radius"] =
        contactRadiusModelName(contactRadiusModelFor(heat.law, heat.contact_radius));
    summary["solver"] = heat.solver == HeatSolverKind::Steady
                            ? std::string("steady")
                            : std::string(heatMethodName(settings.method));
    summary["particles"] = bedCount(mine);
    const PairContacts& pairs = network.contacts().pairs;
    summary["contacts"] = bedPairCount(mine, pairs, true);
    if (config.gas) {
        summary["gas"] = config.gas->name;
        // touching or not, within the lens cutoff
        summary["gas_links"] = bedPairCount(mine, pairs, false);
    }
    if (settings.conductance.radiation) {
        summary["radiation_temperature"] = settings.conductance.radiation->temperature;
    }
}

/// The bed's final state.csv, from rank 0: under MPI the shares gathered there with
/// `temperature` (the own particles').
void writeFinalState(const StageNetwork& network, Particles& bed,
                     std::span<const double> temperature, const std::filesystem::path& dir) {
    if (network.distributed) {
        const Particles whole = network.distributed->bedOnRoot(temperature);
        if (writesOutput()) {
            writeParticlesCsv(dir / "state.csv", whole);
        }
        return;
    }
    std::copy(temperature.begin(), temperature.end(), bed.temperature.begin());
    writeParticlesCsv(dir / "state.csv", bed);
}

} // namespace

Json heatBed(const CaseConfig& config, Particles bed, double plate_z,
             const std::filesystem::path& dir, Progress& progress) {
    const auto start = std::chrono::steady_clock::now();
    const HeatConfig& heat = *config.heat;
    std::filesystem::create_directories(dir);
    // The spheres' materials, then one for every wall: heat needs only the walls' conductivity.
    std::vector<Material> materials = sphereMaterials(config);
    const auto wall_index = static_cast<std::uint16_t>(materials.size());
    materials.push_back(config.wall_material.value_or(config.material));
    bed.setDerived(materials);
    std::fill(bed.temperature.begin(), bed.temperature.end(), heat.initial_temperature);
    std::fill(bed.heat_source.begin(), bed.heat_source.end(), heat.particle_heat_source);

    const Walls walls = cylinderContainer(config.container.radius, plate_z, wall_index);
    HeatSettings settings = heatSettings(heat);
    if (config.gas) {
        settings.conductance.gas = config.gas->properties;
    }
    settings.conductance.radiation = caseRadiation(config);
    std::vector<WallThermalCondition> conditions(walls.size(), WallThermalCondition::adiabatic());
    conditions[*walls.find("bottom")] = WallThermalCondition::fixed(heat.bottom_temperature);
    conditions[*walls.find("plate")] = WallThermalCondition::fixed(heat.top_temperature);
    const std::size_t bottom = *walls.find("bottom");
    const std::size_t top = *walls.find("plate");
    // Under MPI each rank holds its share of the bed and of the network (parallel/
    // DistributedHeat) and every whole-bed number is a sum over the shares (HeatShare.hpp).
    StageNetwork network = stageNetwork(bed, materials, walls, conditions, settings);
    const Particles& mine = network.mine(bed);
    const ConductanceGraph& graph = network.graph;
    requireWallPath(config,
                    network.distributed
                        ? network.distributed->wallPath(bottom, top)
                        : wallPath(graph.particleCount(), graph.pairFirst(), graph.pairSecond(),
                                   graph.wallLinkParticle(), graph.wallLinkWall(), bottom, top),
                    mine, plate_z, dir);

    const double length = plate_z;
    const double area = std::numbers::pi * config.container.radius * config.container.radius;
    const HeightBins bins{0.0, length, static_cast<std::size_t>(heat.bins)};
    const BinWeights weights = binVolumes(mine, bins);
    const BinWeights probe_weights = binVolumes(mine, probeBin(length, heat.bins));
    const std::vector<double> solid_fraction =
        bedBinSolidFraction(weights, mine, config.container.radius);

    // The steady network first: kappa_eff and the steady temperatures tau needs.
    std::vector<double> steady_temperature;
    const SteadyState steady = solveStageSteady(network, bed, steady_temperature);
    const double delta_t = heat.bottom_temperature - heat.top_temperature;
    Json summary = Json::object();
    summariseNetwork(config, settings, network, mine, summary);
    summary["bed_height"] = length;
    summary["steady_heat_flow_bottom"] = steady.wall_heat_flow[bottom];
    summary["steady_heat_flow_top"] = steady.wall_heat_flow[top];
    summary["floating_particles"] = steady.floating_particles;
    if (network.distributed ? network.distributed->graph().variesWithTemperature()
                            : graph.variesWithTemperature()) {
        summary["steady_picard_iterations"] = steady.picard_iterations;
    }
    if (delta_t != 0.0) {
        summary["kappa_eff"] =
            effectiveConductivity(steady.wall_heat_flow[bottom], length, area, delta_t);
    }
    compareWithAffine(config, mine, materials, network.contacts(), top, plate_z, summary);
    const double probe_steady = bedBinTemperature(probe_weights, mine, steady_temperature)[0];
    summary["explicit_stable_dt"] = network.distributed ? network.distributed->explicitBound()
                                                        : explicitStableTimeStep(graph, bed);

    const double estimated_tau = estimatedTau(mine, length, area, summary);
    HeatFrames frames(config.output, dir, network.distributed.get());
    std::vector<double> final_temperature = std::move(steady_temperature);
    if (heat.solver != HeatSolverKind::Steady) {
        const std::vector<double> profile_times = heat.profile_times ? *heat.profile_times
                                                  : std::isfinite(estimated_tau)
                                                      ? steadyProfileTimes(estimated_tau)
                                                      : std::vector<double>{};
        const TransientInputs in{config,
                                 settings,
                                 network.graph,
                                 bins,
                                 weights,
                                 probe_weights,
                                 solid_fraction,
                                 profile_times,
                                 length,
                                 bottom,
                                 top,
                                 probe_steady,
                                 network.distributed.get(),
                                 frames};
        runTransient(in, bed, dir, progress, summary);
        final_temperature.assign(mine.temperature.begin(),
                                 mine.temperature.begin() +
                                     static_cast<std::ptrdiff_t>(mine.localCount()));
    } else {
        frames.write(mine, final_temperature, 0.0); // the one frame: the steady temperatures
    }
    summary["probe_steady_temperature"] = probe_steady;
    summary["wall_time_s"] = secondsSince(start);
    writeFinalState(network, bed, final_temperature, dir);
    if (writesOutput()) {
        writeJsonFile(dir / "summary.json", summary);
    }
    return summary;
}

} // namespace tdem
