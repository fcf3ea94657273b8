#include "tdem/solver/DemSolver.hpp"

#include "../neighbor/SingleThreadScope.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/geometry/Wall.hpp"
#include "tdem/neighbor/ContactSearch.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <random>
#include <vector>

namespace tdem {
namespace {

const std::vector<Material> kGlass{Material{}};

DemSettings settings(double dt, Vec3 gravity = {0.0, 0.0, -9.81}) {
    DemSettings s;
    s.dt = dt;
    s.gravity = gravity;
    return s;
}

TEST(DemSolver, FreeFallIsExactForConstantAcceleration) {
    // Velocity Verlet integrates constant acceleration exactly: z = z0 + v0 t - g t^2 / 2.
    const test::SingleThreadScope serial;
    Particles p;
    p.add({0.0, 0.0, 1.0}, 0.002);
    p.velocity[0] = {0.1, 0.0, 0.5};
    p.angular_velocity[0] = {3.0, -2.0, 1.0};
    Walls walls;
    DemSolver solver(p, walls, kGlass, settings(1e-3));
    solver.run(100);
    const double t = 0.1;
    // 100 additions of dt, each rounding by <= 0.5 ulp(0.1) = 7e-18.
    EXPECT_NEAR(solver.time(), t, 1e-15);
    EXPECT_NEAR(p.position[0].z, 1.0 + 0.5 * t - 0.5 * 9.81 * t * t, 1e-13);
    EXPECT_NEAR(p.position[0].x, 0.1 * t, 1e-15);
    EXPECT_NEAR(p.velocity[0].z, 0.5 - 9.81 * t, 1e-13);
    // A free sphere keeps its spin exactly.
    EXPECT_EQ(p.angular_velocity[0], (Vec3{3.0, -2.0, 1.0}));
}

TEST(DemSolver, RejectsBadSettings) {
    Particles p;
    p.add({0.0, 0.0, 0.01}, 0.002);
    Walls walls = cylinderContainer(0.01, std::nullopt);
    EXPECT_THROW(DemSolver(p, walls, kGlass, settings(0.0)), Error);
    EXPECT_THROW(DemSolver(p, walls, kGlass, settings(std::nan(""))), Error);
    walls.walls[1].material = 3;
    EXPECT_THROW(DemSolver(p, walls, kGlass, settings(1e-7)), Error);
}

TEST(DemSolver, DefaultSkinAndRayleighTimeUseSmallestParticle) {
    Particles p;
    p.add({0.0, 0.0, 0.01}, 0.002);
    p.add({0.0, 0.0, 0.02}, 0.001);
    Walls walls;
    const DemSolver solver(p, walls, kGlass, settings(1e-7));
    EXPECT_DOUBLE_EQ(solver.settings().skin, 0.01 * 0.002); // 0.01 of the smallest diameter
    // t_R is linear in R: half of Table 1's 2.3939e-6 s for R = 1 mm.
    EXPECT_NEAR(rayleighTime(p, kGlass), 0.5 * 2.3939e-6, 0.0001e-6);
}

TEST(DemSolver, SphereOnFloorFeelsHertzForceAndFrictionTorque) {
    // One sphere pressed 1 um into the bottom wall, sliding along +x without spin.
    // Wall = same glass with R* = R, so F_n = 4/3 E* sqrt(R) d^1.5 (+ damping, here v_n = 0):
    // 4/3 * 2.6041667e10 * 0.044721360 * 1e-9 = 1.5528250 N (by hand; the position rounds the
    // overlap to 1e-6 (1 + 2e-13)).
    const double radius = 0.002;
    Particles p;
    p.add({0.0, 0.0, radius - 1e-6}, radius);
    p.velocity[0] = {0.01, 0.0, 0.0};
    Walls walls = cylinderContainer(0.05, std::nullopt);
    DemSolver solver(p, walls, kGlass, settings(1e-7, {}));
    EXPECT_NEAR(p.force[0].z, 1.552824984, 1e-9);
    // Friction opposes the slip, acts at the contact point below the centre:
    // T = (-R e_z) x (F_x e_x) = -R F_x e_y, positive about +y (it starts the sphere rolling).
    EXPECT_LT(p.force[0].x, 0.0);
    EXPECT_EQ(p.force[0].y, 0.0);
    EXPECT_NEAR(p.torque[0].y, -radius * p.force[0].x, 1e-15);
    // The wall feels the reaction.
    EXPECT_EQ(walls.walls[0].force, -p.force[0]);
    EXPECT_EQ(walls.walls[1].force, Vec3{});
}

TEST(DemSolver, PairForcesObeyActionReactionAndTorqueSigns) {
    // i on top of j (n = +z), i sliding along +x: friction on i is -x, on j +x; both torques are
    // +y (R_i F at the bottom of i, R_j F at the top of j), in the ratio of the radii.
    Particles p;
    p.add({0.0, 0.0, 0.0}, 0.002);
    p.add({0.0, 0.0, 0.0029}, 0.001);
    p.velocity[1] = {0.02, 0.0, 0.0};
    Walls walls;
    DemSolver solver(p, walls, kGlass, settings(1e-7, {}));
    EXPECT_EQ(p.force[0], -p.force[1]);
    EXPECT_GT(p.force[1].z, 0.0);
    EXPECT_LT(p.force[1].x, 0.0);
    EXPECT_NEAR(p.torque[1].y, -0.001 * p.force[1].x, 1e-15);
    EXPECT_NEAR(p.torque[0].y, -0.002 * p.force[1].x, 1e-15);
}

TEST(DemSolver, ContactsMatchIndependentSearchAndForcesSumToZero) {
    // A random overlapping cluster in free space (no gravity, no walls): the solver's touching
    // contacts equal findContacts', and the pair forces cancel (third law) to rounding.
    const test::SingleThreadScope serial;
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> coordinate(0.0, 0.02);
    std::uniform_real_distribution<double> size(0.001, 0.002);
    Particles p;
    for (int k = 0; k < 300; ++k) {
        p.add({coordinate(rng), coordinate(rng), coordinate(rng)}, size(rng));
        p.velocity.back() = {coordinate(rng) - 0.01, 0.0, coordinate(rng) - 0.01};
    }
    Walls walls;
    DemSolver solver(p, walls, kGlass, settings(1e-7, {}));
    solver.run(3);
    PairContacts from_solver;
    WallContacts wall_from_solver;
    solver.contacts(from_solver, wall_from_solver);
    PairContacts expected;
    WallContacts wall_expected;
    findContacts(p, walls, expected, wall_expected);
    ASSERT_GT(expected.size(), 100u);
    EXPECT_EQ(from_solver.i, expected.i);
    EXPECT_EQ(from_solver.j, expected.j);
    EXPECT_EQ(from_solver.overlap, expected.overlap);

    Vec3 total;
    double scale = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        total += p.force[i];
        scale += norm(p.force[i]);
    }
    // Each pair adds +F and -F; only the summation order rounds (~N eps relative).
    EXPECT_LT(norm(total), 1e-13 * scale);
    EXPECT_GT(solver.maxRelativeOverlap(), 0.0);
}

} // namespace
} // namespace tdem
