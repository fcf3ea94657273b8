// Issue 2, test 5: resting spheres settle to the Hertz static overlaps (m g / K_n)^(2/3).

#include "tdem/core/Material.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/geometry/Wall.hpp"
#include "tdem/solver/DemSolver.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace tdem {
namespace {

constexpr double kStaticsRadius = 0.002;
constexpr double kGravity = 9.81;

/// Static Hertz overlap under load F: F = 4/3 E* sqrt(R*) d^(3/2).
double hertzOverlap(double load, double e_star, double r_eff) {
    return std::pow(load / (4.0 / 3.0 * e_star * std::sqrt(r_eff)), 2.0 / 3.0);
}

TEST(Statics, ColumnOfSpheresSettlesToHertzOverlapsLevelByLevel) {
    // A vertical column of n spheres on the plane z = 0. The contact under sphere k (counted from
    // the top, k = 1..n) carries k m g; pair contacts have R* = R/2, the floor R* = R.
    Material m;
    m.restitution = 0.3; // strong damping so the column comes to rest quickly
    const int n = 6;
    Particles particles;
    for (int k = 0; k < n; ++k) {
        particles.add({0.0, 0.0, kStaticsRadius * (1.0 + 2.0 * k)},
                      kStaticsRadius); // touching, no overlap
    }
    Walls walls;
    walls.walls.push_back({"bottom", PlaneWall{{0, 0, 0}, {0, 0, 1}, {}}, 0, {}});
    const double dt = 0.2 * rayleighTime(m, kStaticsRadius);
    DemSolver solver(particles, walls, {m}, DemSettings{{0, 0, -kGravity}, dt, 0.0});
    solver.run(40000); // 19 ms, ~1000 periods of the stiffest mode

    const double e_star = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
    const double weight = particles.massOf(0) * kGravity;
    // The column's slowest mode still rings at ~1e-7 of the overlaps after 19 ms (the single
    // sphere below settles to 1e-10): 1e-6 checks the static balance, not the settling.
    const double floor_overlap = kStaticsRadius - particles.position[0].z;
    EXPECT_NEAR(floor_overlap / hertzOverlap(n * weight, e_star, kStaticsRadius), 1.0, 1e-6);
    for (int k = 0; k + 1 < n; ++k) {
        const double overlap =
            2.0 * kStaticsRadius - (particles.position[k + 1].z - particles.position[k].z);
        const double load = (n - 1 - k) * weight; // spheres above this contact
        EXPECT_NEAR(overlap / hertzOverlap(load, e_star, 0.5 * kStaticsRadius), 1.0, 1e-6)
            << "level " << k;
    }
    // The floor carries the whole column.
    EXPECT_NEAR(walls.walls[0].force.z / (-n * weight), 1.0, 1e-6);
}

TEST(Statics, SphereRestingOnPlane) {
    Material m;
    m.restitution = 0.3;
    Particles particles;
    particles.add({0.0, 0.0, kStaticsRadius}, kStaticsRadius);
    Walls walls;
    walls.walls.push_back({"bottom", PlaneWall{{0, 0, 0}, {0, 0, 1}, {}}, 0, {}});
    DemSolver solver(particles, walls, {m},
                     DemSettings{{0, 0, -kGravity}, 0.2 * rayleighTime(m, kStaticsRadius), 0.0});
    solver.run(20000);
    const double e_star = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
    const double expected = hertzOverlap(particles.massOf(0) * kGravity, e_star, kStaticsRadius);
    EXPECT_NEAR((kStaticsRadius - particles.position[0].z) / expected, 1.0, 1e-9);
    EXPECT_NEAR(norm(particles.velocity[0]), 0.0, 1e-12);
}

} // namespace
} // namespace tdem
