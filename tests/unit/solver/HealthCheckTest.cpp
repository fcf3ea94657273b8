#include "tdem/solver/HealthCheck.hpp"

#include "../ErrorMessage.hpp"
#include "tdem/config/CaseConfig.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/solver/DemSolver.hpp"
#include "tdem/workflow/Insertion.hpp"

#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <gtest/gtest.h>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>

namespace tdem {
namespace {

constexpr double kHealthRadius = 1e-3;
constexpr double kHealthCylinderRadius = 6e-3;

using test::expectContains;
using test::messageOf;

/// Rayleigh time from its definition, t_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766).
double rayleigh(const Material& m, double radius) {
    const double shear = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
    return std::numbers::pi * radius * std::sqrt(m.density / shear) /
           (0.1631 * m.poisson_ratio + 0.8766);
}

/// 100 spheres settling in a cylinder under a plate, stored in reverse order so that a particle's
/// id (what messages name) is not its index.
struct HealthBed {
    Particles particles;
    Walls walls;
    std::unique_ptr<DemSolver> solver;
    double plate_z = 0.0;

    HealthBed() {
        plate_z = insertionHeight(100, kHealthRadius, kHealthCylinderRadius, 0.3);
        insertRandomSpheres(particles, 100, kHealthRadius, {kHealthCylinderRadius, 0.0, plate_z},
                            3);
        std::vector<std::uint32_t> reversed(100);
        std::iota(reversed.rbegin(), reversed.rend(), 0u);
        particles.permute(reversed);
        walls = cylinderContainer(kHealthCylinderRadius, plate_z);
        Material m;
        m.youngs_modulus = 1e7;
        DemSettings settings;
        settings.dt = 0.2 * rayleigh(m, kHealthRadius);
        solver = std::make_unique<DemSolver>(particles, walls, std::vector<Material>{m}, settings);
        solver->run(200);
    }
    HealthBed(const HealthBed&) = delete;
    HealthBed& operator=(const HealthBed&) = delete;
};

TEST(HealthCheck, HealthyBedPassesAndReports) {
    HealthBed bed;
    const HealthReport report = checkHealth(*bed.solver, bed.walls, {});
    double fastest = 0.0;
    for (const Vec3& v : bed.particles.velocity) {
        fastest = std::max(fastest, std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z));
    }
    EXPECT_EQ(report.max_speed, fastest);
    EXPECT_GT(report.max_relative_overlap, 0.0); // the spheres rest on the floor
    EXPECT_LT(report.max_relative_overlap, 0.05);
}

TEST(HealthCheck, NonFiniteValueNamesParticleFieldAndStep) {
    HealthBed bed;
    ASSERT_EQ(bed.particles.id[17], 82u);
    bed.particles.velocity[17].y = std::numeric_limits<double>::quiet_NaN();
    const std::string message = messageOf([&] { checkHealth(*bed.solver, bed.walls, {}); });
    expectContains(message, "NaN in particle 82 velocity at step 200");
    expectContains(message, "blew up");
    bed.particles.velocity[17].y = 0.0;
    bed.particles.position[40].z = std::numeric_limits<double>::infinity();
    expectContains(messageOf([&] { checkHealth(*bed.solver, bed.walls, {}); }),
                   "infinite value in particle 59 position");
}

TEST(HealthCheck, EscapedParticleNamesTheWall) {
    HealthBed bed;
    const Vec3 kept = bed.particles.position[3];
    bed.particles.position[3] = {kHealthCylinderRadius + 0.003, 0.0, 0.003};
    std::string message = messageOf([&] { checkHealth(*bed.solver, bed.walls, {}); });
    expectContains(message, "particle 96 is outside the container at step 200");
    expectContains(message, "0.003 m beyond wall 'side' (cylinder of radius 0.006 m)");

    bed.particles.position[3] = {0.0, 0.0, -0.002};
    expectContains(messageOf([&] { checkHealth(*bed.solver, bed.walls, {}); }),
                   "0.002 m beyond wall 'bottom'");

    // 1 mm above the plate: outside with no margin, tolerated with a 2 mm one.
    bed.particles.position[3] = {0.0, 0.0, bed.plate_z + 0.001};
    HealthLimits limits;
    expectContains(messageOf([&] { checkHealth(*bed.solver, bed.walls, limits); }),
                   "beyond wall 'plate'");
    limits.escape_margin = 0.002;
    EXPECT_NO_THROW(checkHealth(*bed.solver, bed.walls, limits));
    bed.particles.position[3] = kept;
}

/// Two glass spheres (restitution 1) approaching head-on at `speed` along x, no gravity, with a
/// gap they close in `gap_steps` steps: with gap_steps = 0.1 the first step into contact lands at
/// an overlap of 0.9 speed dt.
struct Impact {
    Particles particles;
    Walls walls;
    Material material;
    std::unique_ptr<DemSolver> solver;
    double speed;

    Impact(double dt_fraction, double relative_speed, double gap_steps = 0.1)
        : speed(relative_speed) {
        material.restitution = 1.0;
        const double dt = dt_fraction * rayleigh(material, kHealthRadius);
        const double gap = gap_steps * speed * dt;
        particles.add({kHealthRadius + 0.5 * gap, 0.0, 0.0}, kHealthRadius);
        particles.add({-kHealthRadius - 0.5 * gap, 0.0, 0.0}, kHealthRadius);
        particles.velocity[0] = {-0.5 * speed, 0.0, 0.0};
        particles.velocity[1] = {0.5 * speed, 0.0, 0.0};
        solver = std::make_unique<DemSolver>(particles, walls, std::vector<Material>{material},
                                             DemSettings{{}, dt, 0.1 * kHealthRadius});
    }
};

TEST(HealthCheck, TooLargeStepInterpenetratesAndIsNamed) {
    // dt = 2 t_R at 150 m/s: the spheres close 0.9 x 150 m/s x 2 t_R = 32% of the radius in
    // their first step of contact, past the 25% bound, while the true Hertz peak overlap is 13%.
    Impact impact(2.0, 150.0);
    const double expected = 0.9 * impact.speed * impact.solver->dt() / kHealthRadius;
    std::string message = "no error";
    for (int step = 0; step < 10 && message == "no error"; ++step) {
        impact.solver->step();
        message = messageOf([&] { checkHealth(*impact.solver, impact.walls, {}); });
    }
    expectContains(message, fmt::format("overlap of particles 0 and 1 is {:.3g}% of the radius "
                                        "(limit 25%) at step 1",
                                        100.0 * expected));
    expectContains(message, "is 2 t_R");
    expectContains(message, "use dt_fraction <= 0.3");
}

TEST(HealthCheck, SameImpactWithASafeStepPassesAtTheHertzOverlap) {
    Impact impact(0.2, 150.0);
    // Hertz peak overlap, d = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), m* = m/2, R* = R/2,
    // E* = E / (2 (1 - nu^2)) for two equal spheres.
    const Material& m = impact.material;
    const double mass = m.density * 4.0 / 3.0 * std::numbers::pi * std::pow(kHealthRadius, 3);
    const double e_star = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
    const double peak = std::pow(15.0 * 0.5 * mass * impact.speed * impact.speed /
                                     (16.0 * e_star * std::sqrt(0.5 * kHealthRadius)),
                                 0.4);
    HealthLimits limits;
    // Closed and undamped: the energy stays at its start.
    limits.reference_energy = impact.particles.kineticEnergy();
    double worst = 0.0;
    for (int step = 0; step < 200; ++step) {
        impact.solver->step();
        worst =
            std::max(worst, checkHealth(*impact.solver, impact.walls, limits).max_relative_overlap);
    }
    // Velocity Verlet at dt = 0.2 t_R (~10 steps per contact) resolves the peak within 0.2%
    // (a Python replay of the same scheme at 30 m/s gave 3.56% against 3.565%).
    EXPECT_NEAR(worst, peak / kHealthRadius, 0.01 * peak / kHealthRadius);
    EXPECT_LT(worst, limits.max_relative_overlap);
}

TEST(HealthCheck, EnergyGrowthInAClosedSystemNamesTheFastestParticle) {
    Impact impact(0.2, 2.0, 100.0); // apart for 100 steps
    HealthLimits limits;
    limits.reference_energy = impact.particles.kineticEnergy();
    impact.solver->run(3);
    EXPECT_NO_THROW(checkHealth(*impact.solver, impact.walls, limits));
    // Doubling one sphere's speed multiplies its kinetic energy, half the total, by four:
    // the total grows 2.5 times.
    impact.particles.velocity[1] = impact.particles.velocity[1] * 2.0;
    const std::string message =
        messageOf([&] { checkHealth(*impact.solver, impact.walls, limits); });
    expectContains(message, fmt::format("grew from {:.6g} J to {:.6g} J", *limits.reference_energy,
                                        2.5 * *limits.reference_energy));
    expectContains(message, "fastest is particle 1 at 2 m/s");
}

} // namespace
} // namespace tdem
