#include "tdem/workflow/DenseBed.hpp"

#include "tdem/analysis/BulkRegion.hpp"
#include "tdem/analysis/ContactStatistics.hpp"
#include "tdem/config/CaseConfig.hpp"
#include "tdem/contact/ContactGeometry.hpp"
#include "tdem/io/AtomicFile.hpp"
#include "tdem/io/ParticleFile.hpp"
#include "tdem/neighbor/ContactSearch.hpp"
#include "tdem/solver/DemSolver.hpp"
#include "tdem/workflow/Insertion.hpp"
#include "tdem/workflow/Progress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <ostream>
#include <sstream>

namespace tdem {
namespace {

double kineticEnergyPerParticle(const Particles& p) {
    return p.kineticEnergy() / static_cast<double>(p.size());
}

void stopAll(Particles& p) {
    std::fill(p.velocity.begin(), p.velocity.end(), Vec3{});
    std::fill(p.angular_velocity.begin(), p.angular_velocity.end(), Vec3{});
}

/// Runs the DEM on `p` with material `m` until the kinetic energy per particle is below
/// `threshold` (checked every 250 steps, after at least `min_steps`), at most `max_steps`.
/// With `quenched`, kinetic-energy damping: every 25 steps, once the kinetic energy has passed a
/// maximum, all particles are stopped. The bed then moves as a whole towards its equilibrium
/// (elastic energy turns into motion) and the motion is taken out at each peak: a stiffened bed
/// relaxes in a few elastic wave transits instead of bouncing. (Stopping each particle that moves
/// against its own force instead freezes the collective expansion: the overlaps stay.)
/// `slippery_walls`: the walls without friction (the spheres keep theirs).
std::uint64_t relax(Particles& p, Walls& walls, const Material& m, double threshold,
                    std::uint64_t min_steps, std::uint64_t max_steps, bool quenched,
                    const DenseBedLog& log, bool slippery_walls = false) {
    const auto start = std::chrono::steady_clock::now();
    DemSettings settings;
    settings.dt = 0.2 * rayleighTime(m, p.radius.front());
    Material wall_material = m;
    wall_material.friction = slippery_walls ? 0.0 : m.friction;
    for (Wall& wall : walls.walls) {
        wall.material = 1;
    }
    DemSolver solver(p, walls, {m, wall_material}, settings);
    double last_energy = 0.0;
    while (solver.stepCount() < max_steps) {
        for (int s = 0; s < 10; ++s) {
            solver.run(25);
            if (quenched) {
                const double energy = p.kineticEnergy();
                if (energy < last_energy) {
                    stopAll(p);
                    last_energy = 0.0;
                } else {
                    last_energy = energy;
                }
            }
        }
        if (solver.stepCount() >= min_steps && kineticEnergyPerParticle(p) < threshold) {
            break;
        }
    }
    if (log) {
        log(fmt::format(
            "bed stage E = {:.0e} Pa: {} steps of {:.2e} s, per particle KE {:.2e} J, "
            "elastic {:.2e} J; {:.1f} s",
            m.youngs_modulus, solver.stepCount(), settings.dt, kineticEnergyPerParticle(p),
            solver.elasticEnergy() / static_cast<double>(p.size()), secondsSince(start)));
    }
    for (Wall& wall : walls.walls) {
        wall.material = 0;
    }
    return solver.stepCount();
}

std::string specLine(const DenseBedSpec& spec) {
    return fmt::format("# tdem dense bed: count={} radius={:.17g} container_radius={:.17g} "
                       "youngs_modulus={:.17g} seed={}",
                       spec.count, spec.radius, spec.container_radius, spec.youngs_modulus,
                       spec.seed);
}

} // namespace

Material paperGlass(double youngs_modulus) {
    Material m;
    m.youngs_modulus = youngs_modulus;
    return m;
}

DenseBed makeDenseBed(const DenseBedSpec& spec, const DenseBedLog& log) {
    const auto start = std::chrono::steady_clock::now();
    DenseBed bed;
    InsertionRegion region;
    region.cylinder_radius = spec.container_radius;
    region.z_max = insertionHeight(spec.count, spec.radius, spec.container_radius, 0.3);
    insertRandomSpheres(bed.particles, spec.count, spec.radius, region, spec.seed);
    bed.walls = cylinderContainer(spec.container_radius, std::nullopt);
    Particles& p = bed.particles;

    // Kinetic energy scale: lifting a particle by a tenth of its radius (m g R / 10); relaxed
    // means a thousandth of that (rms speed ~ 1 mm/s for the paper's beads).
    const double weight =
        paperGlass(spec.youngs_modulus).density * sphereVolume(spec.radius) * 9.81;
    const double threshold = 1e-4 * weight * spec.radius;

    // Settle soft. The top layer falls ~half the column height: give it that time at least.
    Material soft = paperGlass(std::min(5.0e6, spec.youngs_modulus));
    soft.restitution = 0.5;
    const double fall_time = std::sqrt(region.z_max / 9.81);
    const auto fall_steps =
        static_cast<std::uint64_t>(fall_time / (0.2 * rayleighTime(soft, spec.radius)));
    std::uint64_t steps = 0;
    steps += relax(p, bed.walls, soft, threshold, fall_steps, 2 * fall_steps, false, log);
    steps += relax(p, bed.walls, soft, 1e-2 * threshold, 250, 1500, true, log);

    // Stiffen in x10 stages. Each shrinks the equilibrium overlaps by 10^(2/3) ~ 4.6 and releases
    // ~10x the stored elastic energy; kinetic-energy damping takes it out while the column expands
    // to its new equilibrium. That takes about one period of the column's slowest (compression)
    // mode, ~900 steps at 5e6 Pa for the paper's 70 R column, growing as E^(1/6) in steps (period
    // ~ E^(-1/3), dt ~ E^(-1/2)) and with the column's height (a wave crosses it): each stage gets
    // two periods.
    //
    // In a column taller than the paper's, the side wall's friction carries the weight (Janssen):
    // the soft bed's large overlaps are then locked in by friction, stiffening scales every force
    // alike and the bed stays in equilibrium with its overlaps, storing 10x the energy per stage
    // (a 900 R column: 3e-5 J to 0.26 J per sphere) and springing apart at the end. So tall
    // columns stiffen against frictionless walls, where the bed can expand (20 000 spheres, 200 R:
    // elastic energy per sphere 2.3e-6, 1.2e-6, 2.6e-7, 4.8e-8 J over the stages, as Hertz
    // predicts), and land with the real wall friction.
    double top = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        top = std::max(top, p.position[i].z + p.radius[i]);
    }
    const double column_factor = std::max(1.0, top / (80.0 * spec.radius));
    for (double e = 10.0 * soft.youngs_modulus; e <= spec.youngs_modulus * (1.0 + 1e-12);
         e *= 10.0) {
        Material stage = soft;
        stage.youngs_modulus = e;
        const double period_steps =
            column_factor * 900.0 * std::pow(e / soft.youngs_modulus, 1.0 / 6.0);
        const auto stage_steps = static_cast<std::uint64_t>(2.0 * period_steps);
        steps += relax(p, bed.walls, stage, 0.0, stage_steps, stage_steps, true, log,
                       column_factor > 1.0);
    }
    // Stopping all particles also stops the few that are still falling into contact (gaps of a
    // few overlaps); let them land with the real damping before the bed is frozen.
    Material last = soft;
    last.youngs_modulus = spec.youngs_modulus;
    const auto landing_steps = static_cast<std::uint64_t>(column_factor * 6000.0);
    steps += relax(p, bed.walls, last, 0.0, landing_steps, landing_steps, false, log);
    stopAll(p);
    std::fill(p.force.begin(), p.force.end(), Vec3{});
    std::fill(p.torque.begin(), p.torque.end(), Vec3{});
    bed.materials = {paperGlass(spec.youngs_modulus)};
    p.setDerived(bed.materials);
    bed.stats = measureDenseBed(spec, p);
    bed.stats.seconds = secondsSince(start);
    bed.stats.steps = steps;
    return bed;
}

DenseBedStats measureDenseBed(const DenseBedSpec& spec, const Particles& p) {
    DenseBedStats stats;
    const Walls walls = cylinderContainer(spec.container_radius, std::nullopt);
    PairContacts pairs;
    WallContacts wall_contacts;
    findContacts(p, walls, pairs, wall_contacts);
    stats.contacts_per_particle = meanCoordination(p.size(), pairs);
    stats.wall_contacts_per_particle =
        static_cast<double>(wall_contacts.size()) / static_cast<double>(p.size());
    stats.kinetic_energy = kineticEnergyPerParticle(p);
    for (std::size_t i = 0; i < p.size(); ++i) {
        stats.height = std::max(stats.height, p.position[i].z + p.radius[i]);
    }
    BulkRegion bulk;
    bulk.z_top = stats.height;
    bulk.radius = spec.container_radius;
    bulk.margin = 2.0 * spec.radius;
    stats.solid_fraction = bulk.volume() > 0.0 ? bulkSolidFraction(p, bulk) : 0.0;
    return stats;
}

DenseBed loadOrMakeDenseBed(const DenseBedSpec& spec, const std::filesystem::path& cache_path,
                            const DenseBedLog& log) {
    std::ifstream in(cache_path);
    std::string line;
    if (in && std::getline(in, line) && line == specLine(spec)) {
        DenseBedStats making;
        std::getline(in, line); // # steps N seconds S
        std::istringstream made(line);
        std::string word;
        made >> word >> word >> making.steps >> word >> making.seconds;
        in.close();
        ParticleFileContents contents = readParticleFile(cache_path);
        if (contents.particles.size() == spec.count) {
            DenseBed bed;
            bed.particles = std::move(contents.particles);
            bed.walls = cylinderContainer(spec.container_radius, std::nullopt);
            bed.materials = {paperGlass(spec.youngs_modulus)};
            bed.particles.setDerived(bed.materials);
            bed.stats = measureDenseBed(spec, bed.particles);
            bed.stats.steps = making.steps;
            bed.stats.seconds = making.seconds;
            return bed;
        }
    }
    DenseBed bed = makeDenseBed(spec, log);
    writeFileAtomic(cache_path, [&](std::ostream& out) {
        out << specLine(spec) << '\n'
            << fmt::format("# steps {} seconds {:.3f}\n", bed.stats.steps, bed.stats.seconds)
            << particlesToCsv(bed.particles);
    });
    return bed;
}

} // namespace tdem
