#include "tdem/solver/HealthCheck.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/solver/DemSolver.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <string>

namespace tdem {
namespace {

bool finite(const Vec3& v) noexcept {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

const char* nonFiniteKind(const Vec3& v) noexcept {
    return std::isnan(v.x) || std::isnan(v.y) || std::isnan(v.z) ? "NaN" : "infinite value";
}

std::string when(const DemSolver& solver) {
    return fmt::format("at step {} (t = {:.6g} s)", solver.stepCount(), solver.time());
}

/// The time-step remedy: dt against the Rayleigh time, with advice when dt is the likely cause.
std::string timeStepAdvice(const DemSolver& solver, const char* otherwise) {
    const double t_r = rayleighTime(solver.particles(), solver.materials());
    const double fraction = solver.dt() / t_r;
    const std::string ratio = fmt::format("dt = {:.4g} s is {:.3g} t_R (Rayleigh time {:.4g} s of "
                                          "the smallest sphere)",
                                          solver.dt(), fraction, t_r);
    if (fraction > kAdvisedDtFraction) {
        return ratio + fmt::format("; use dt_fraction <= {} and resume from the last checkpoint",
                                   kAdvisedDtFraction);
    }
    return ratio + "; " + otherwise;
}

[[noreturn]] void fail(const std::string& message) {
    throw Error("health check: " + message);
}

void checkFinite(const DemSolver& solver) {
    const Particles& p = solver.particles();
    for (std::size_t i = 0; i < p.localCount(); ++i) {
        const std::pair<const char*, const Vec3*> fields[] = {
            {"position", &p.position[i]},
            {"velocity", &p.velocity[i]},
            {"angular velocity", &p.angular_velocity[i]},
            {"force", &p.force[i]},
            {"torque", &p.torque[i]}};
        for (const auto& [name, value] : fields) {
            if (!finite(*value)) {
                fail(fmt::format("{} in particle {} {} {}: the integration blew up; {}",
                                 nonFiniteKind(*value), p.id[i], name, when(solver),
                                 timeStepAdvice(solver, "check the case's material values and "
                                                        "initial state")));
            }
        }
    }
}

std::string describeWall(const Wall& wall) {
    if (const auto* plane = std::get_if<PlaneWall>(&wall.shape)) {
        return fmt::format("plane through ({:.4g}, {:.4g}, {:.4g}) m", plane->point.x,
                           plane->point.y, plane->point.z);
    }
    const auto& cylinder = std::get<CylinderWall>(wall.shape);
    return fmt::format("cylinder of radius {:.4g} m", cylinder.radius);
}

void checkInside(const DemSolver& solver, const Walls& walls, const HealthLimits& limits) {
    const Particles& p = solver.particles();
    for (const Wall& wall : walls.walls) {
        for (std::size_t i = 0; i < p.localCount(); ++i) {
            // overlap - radius is how far the centre is behind the wall's surface.
            const double depth = wall.contact(p.position[i], p.radius[i]).overlap - p.radius[i];
            if (depth > limits.escape_margin) {
                fail(fmt::format(
                    "particle {} is outside the container {}: its centre is {:.4g} m beyond "
                    "wall '{}' ({}), margin {:.4g} m; a particle leaves only when an unstable "
                    "contact shoots it out: {}",
                    p.id[i], when(solver), depth, wall.name, describeWall(wall),
                    limits.escape_margin,
                    timeStepAdvice(solver, "check that the walls enclose the initial bed")));
            }
        }
    }
}

double checkOverlaps(const DemSolver& solver, const HealthLimits& limits) {
    const Particles& p = solver.particles();
    PairContacts pairs;
    WallContacts wall_contacts;
    solver.contacts(pairs, wall_contacts);
    double worst = 0.0;
    std::string who;
    for (std::size_t c = 0; c < pairs.size(); ++c) {
        const double ratio =
            pairs.overlap[c] / std::min(p.radius[pairs.i[c]], p.radius[pairs.j[c]]);
        if (ratio > worst) {
            worst = ratio;
            who = fmt::format("particles {} and {}", p.id[pairs.i[c]], p.id[pairs.j[c]]);
        }
    }
    for (std::size_t c = 0; c < wall_contacts.size(); ++c) {
        const std::uint32_t i = wall_contacts.particle[c];
        const double ratio = wall_contacts.overlap[c] / p.radius[i];
        if (ratio > worst) {
            worst = ratio;
            who = fmt::format("particle {} and wall '{}'", p.id[i],
                              solver.walls().walls[wall_contacts.wall[c]].name);
        }
    }
    if (worst > limits.max_relative_overlap) {
        fail(fmt::format("overlap of {} is {:.3g}% of the radius (limit {:.3g}%) {}: {}", who,
                         100.0 * worst, 100.0 * limits.max_relative_overlap, when(solver),
                         timeStepAdvice(solver, "the contact is loaded far beyond Hertz's range: "
                                                "lower the impact speed or the plate load")));
    }
    return worst;
}

} // namespace

HealthReport checkHealth(const DemSolver& solver, const Walls& walls, const HealthLimits& limits) {
    checkFinite(solver);
    checkInside(solver, walls, limits);
    HealthReport report;
    report.max_relative_overlap = checkOverlaps(solver, limits);

    const Particles& p = solver.particles();
    std::size_t fastest = 0;
    for (std::size_t i = 0; i < p.localCount(); ++i) {
        const double speed = std::sqrt(norm2(p.velocity[i]));
        if (speed > report.max_speed) {
            report.max_speed = speed;
            fastest = i;
        }
    }
    report.mechanical_energy =
        p.kineticEnergy() + solver.elasticEnergy() + solver.gravitationalEnergy();
    if (limits.reference_energy) {
        const double reference = *limits.reference_energy;
        const double bound = reference + limits.energy_growth * std::abs(reference);
        if (report.mechanical_energy > bound) {
            fail(fmt::format("the mechanical energy of a closed system grew from {:.6g} J to "
                             "{:.6g} J (allowed {:.3g}% growth) {}; the fastest is particle {} "
                             "at {:.4g} m/s: {}",
                             reference, report.mechanical_energy, 100.0 * limits.energy_growth,
                             when(solver), p.id[fastest], report.max_speed,
                             timeStepAdvice(solver, "check that no wall moves (the check is "
                                                    "for closed systems)")));
        }
    }
    return report;
}

} // namespace tdem
