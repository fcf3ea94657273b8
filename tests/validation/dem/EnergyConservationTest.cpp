// Issue 2, test 4: a box of elastic, frictionless spheres conserves kinetic + elastic energy.

#include "tdem/core/Material.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/geometry/Wall.hpp"
#include "tdem/solver/DemSolver.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace tdem {
namespace {

TEST(EnergyConservation, ElasticFrictionlessBoxOverThousandsOfSteps) {
    Material m;
    m.restitution = 1.0;
    m.friction = 0.0;
    const double radius = 0.002;
    const double side = 0.035; // 300 spheres: solid fraction 0.23, many collisions per particle
    Walls walls;
    walls.walls.push_back({"x-", PlaneWall{{0, 0, 0}, {1, 0, 0}, {}}, 0, {}});
    walls.walls.push_back({"x+", PlaneWall{{side, 0, 0}, {-1, 0, 0}, {}}, 0, {}});
    walls.walls.push_back({"y-", PlaneWall{{0, 0, 0}, {0, 1, 0}, {}}, 0, {}});
    walls.walls.push_back({"y+", PlaneWall{{0, side, 0}, {0, -1, 0}, {}}, 0, {}});
    walls.walls.push_back({"z-", PlaneWall{{0, 0, 0}, {0, 0, 1}, {}}, 0, {}});
    walls.walls.push_back({"z+", PlaneWall{{0, 0, side}, {0, 0, -1}, {}}, 0, {}});

    Particles particles;
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> coordinate(radius, side - radius);
    std::normal_distribution<double> speed(0.0, 0.5);
    while (particles.size() < 300) {
        const Vec3 x{coordinate(rng), coordinate(rng), coordinate(rng)};
        const bool free = std::none_of(particles.position.begin(), particles.position.end(),
                                       [&](const Vec3& y) { return norm(x - y) < 2.0 * radius; });
        if (free) {
            const std::size_t i = particles.add(x, radius);
            particles.velocity[i] = {speed(rng), speed(rng), speed(rng)};
        }
    }
    const double dt = 0.2 * rayleighTime(m, radius);
    DemSolver solver(particles, walls, {m}, DemSettings{{0, 0, 0}, dt, 0.0});

    const double e0 = particles.kineticEnergy() + solver.elasticEnergy();
    double worst = 0.0;
    const int steps = 20000; // ~10 ms: each sphere collides ~10 times
    for (int s = 0; s < steps; ++s) {
        solver.step();
        if (s % 10 == 0) {
            const double e = particles.kineticEnergy() + solver.elasticEnergy();
            worst = std::max(worst, std::abs(e / e0 - 1.0));
        }
    }
    const double e_end = particles.kineticEnergy() + solver.elasticEnergy();
    // Velocity Verlet is symplectic for this conservative system: no drift, only an O(dt^2)
    // fluctuation while contacts are active (measured ~1e-5 at dt = 0.2 t_R).
    EXPECT_LT(worst, 1e-4);
    EXPECT_LT(std::abs(e_end / e0 - 1.0), 1e-4);
    // No friction: nothing may start to spin.
    double spin = 0.0;
    for (const Vec3& w : particles.angular_velocity) {
        spin = std::max(spin, norm(w));
    }
    EXPECT_EQ(spin, 0.0);
    RecordProperty("worst_relative_energy_error", std::to_string(worst));
}

} // namespace
} // namespace tdem
