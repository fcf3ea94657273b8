#include "tdem/geometry/Wall.hpp"
#include "tdem/solver/DemSolver.hpp"

#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <limits>
#include <omp.h>
#include <random>
#include <vector>

namespace tdem {
namespace {

constexpr double kDeterminismRadius = 0.002;
constexpr double kContainerRadius = 0.012;

/// Non-overlapping spheres at seeded random positions in the container, with random velocities so
/// that collisions (and friction, damping, wall contacts, list rebuilds) start at once.
Particles randomColumn(std::size_t count, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> height(kDeterminismRadius, 0.1); // solid fraction ~0.25
    const double reach = kContainerRadius - kDeterminismRadius;
    Particles p;
    while (p.size() < count) {
        const Vec3 x{reach * unit(rng), reach * unit(rng), height(rng)};
        if (x.x * x.x + x.y * x.y >= reach * reach) {
            continue;
        }
        bool free = true;
        for (const Vec3& other : p.position) {
            free = free && norm2(x - other) >= 4.0 * kDeterminismRadius * kDeterminismRadius;
        }
        if (free) {
            p.add(x, kDeterminismRadius);
            p.velocity.back() = Vec3{unit(rng), unit(rng), unit(rng)} * 0.5;
        }
    }
    return p;
}

struct State {
    std::vector<Vec3> position;
    std::vector<Vec3> velocity;
    std::vector<Vec3> angular_velocity;
    std::size_t builds = 0;
    std::size_t pair_contacts = 0; ///< summed over snapshots every 100 steps
    std::size_t wall_contacts = 0;
    std::size_t cross_slots = 0; ///< at the end (PairBlocks)
    std::size_t entries = 0;     ///< list entries at the end
};

struct FallOptions {
    int threads = 1;
    double skin = 0.0;     ///< DemSettings' (0: the default, which grows while spheres are fast)
    double max_skin = 0.0; ///< DemSettings'
    std::size_t sort_interval = 1;
    std::size_t block_size = 0; ///< DemSettings'
    std::size_t flat_scatter_from = DemSettings{}.flat_scatter_from;
};

State fall(const FallOptions& o) {
    const int previous = omp_get_max_threads();
    omp_set_num_threads(o.threads);
    Particles p = randomColumn(250, 2024);
    Walls walls = cylinderContainer(kContainerRadius, std::nullopt);
    Material soft; // the paper's glass, softened so that a short run has many collisions
    soft.youngs_modulus = 5e7;
    const std::vector<Material> materials{soft};
    DemSettings settings;
    settings.dt = 0.2 * rayleighTime(p, materials);
    settings.parallel_threshold = 0; // a small bed, but every loop must really run on 2 threads
    settings.skin = o.skin;
    settings.max_skin = o.max_skin;
    settings.sort_interval = o.sort_interval;
    settings.block_size = o.block_size;
    settings.flat_scatter_from = o.flat_scatter_from;
    DemSolver solver(p, walls, materials, settings);
    State state;
    PairContacts pairs;
    WallContacts wall_contacts;
    for (int chunk = 0; chunk < 15; ++chunk) {
        solver.run(100);
        solver.contacts(pairs, wall_contacts);
        state.pair_contacts += pairs.size();
        state.wall_contacts += wall_contacts.size();
    }
    omp_set_num_threads(previous);
    state.position = p.position;
    state.velocity = p.velocity;
    state.angular_velocity = p.angular_velocity;
    state.builds = solver.neighbors().builds();
    state.cross_slots = solver.neighbors().blocks().slots();
    state.entries = solver.neighbors().pairEntries();
    return state;
}

void expectSameState(const State& one, const State& two) {
    ASSERT_EQ(one.position.size(), two.position.size());
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < one.position.size(); ++i) {
        mismatches += one.position[i] == two.position[i] ? 0 : 1;
        mismatches += one.velocity[i] == two.velocity[i] ? 0 : 1;
        mismatches += one.angular_velocity[i] == two.angular_velocity[i] ? 0 : 1;
    }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_EQ(one.builds, two.builds);
}

TEST(Determinism, OneAndTwoThreadsGiveBitwiseIdenticalState) {
    // Every force is summed in a fixed order (a block's own entries in entry order, then the
    // cross slots aimed at it in slot order, see PairBlocks), so the thread count must not
    // change a single bit. 250 spheres are one block by default: this is the order within one.
    const State one = fall({1});
    const State two = fall({2});
    // The run must exercise what could break determinism: contacts with friction and damping,
    // wall contacts and neighbour-list rebuilds.
    EXPECT_GT(one.builds, 5u); // seed 2024 gives 74 builds, 113 and 44 contacts
    EXPECT_GT(one.pair_contacts, 50u);
    EXPECT_GT(one.wall_contacts, 20u);
    expectSameState(one, two);
}

TEST(Determinism, OneAndTwoThreadsAgreeBitwiseWhenManyEntriesCrossBlocks) {
    // Blocks of 16 spheres: 40 % of the pairs join two blocks, so their forces travel through the
    // cross slots, and the two threads' blocks meet in many spheres' sums. One thread finishes
    // each block right after its pairs, two after a barrier: the same sums either way.
    FallOptions o;
    o.block_size = 16;
    const State one = fall(o);
    o.threads = 2;
    const State two = fall(o);
    EXPECT_GT(4 * one.cross_slots, one.entries);
    EXPECT_GT(one.cross_slots, 30u);
    expectSameState(one, two);
}

TEST(Determinism, OneAndTwoThreadsAgreeBitwiseEntryByEntry) {
    // The sums that large beds use (DemSettings::flat_scatter_from), with many cross entries.
    FallOptions o;
    o.block_size = 16;
    o.flat_scatter_from = 0;
    const State one = fall(o);
    o.threads = 2;
    const State two = fall(o);
    EXPECT_GT(one.cross_slots, 30u);
    expectSameState(one, two);
}

TEST(Determinism, EntryByEntrySumsEqualTheRowSumsToRoundOff) {
    // The same forces and torques, summed in another order. A lattice of spheres 0.5 % closer
    // than touching, in random motion (so that damping and the tangential spring's first step
    // give every contact its own force and torque), the first layer on the floor; both
    // solvers compute the forces once (their constructors), in blocks of 16 so that cross
    // entries are summed too.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const double spacing = 0.995 * 2.0 * kDeterminismRadius;
    Particles p;
    for (int k = 0; k < 8; ++k) {
        for (int a = -2; a <= 2; ++a) {
            for (int b = -2; b <= 2; ++b) {
                const Vec3 x{a * spacing, b * spacing, 0.995 * kDeterminismRadius + k * spacing};
                if (std::hypot(x.x, x.y) + kDeterminismRadius <
                    kContainerRadius + 0.01 * kDeterminismRadius) {
                    p.add(x, kDeterminismRadius);
                    p.velocity.back() = Vec3{unit(rng), unit(rng), unit(rng)} * 0.5;
                    p.angular_velocity.back() = Vec3{unit(rng), unit(rng), unit(rng)} * 200.0;
                }
            }
        }
    }
    Walls walls = cylinderContainer(kContainerRadius, std::nullopt);
    Material soft;
    soft.youngs_modulus = 5e7;
    const std::vector<Material> materials{soft};
    DemSettings settings;
    settings.dt = 0.2 * rayleighTime(p, materials);
    settings.parallel_threshold = 0;
    settings.block_size = 16;
    Particles rows = p;
    Particles flat = p;
    Walls rows_walls = walls;
    Walls flat_walls = walls;
    settings.flat_scatter_from = std::numeric_limits<std::size_t>::max();
    const DemSolver by_rows(rows, rows_walls, materials, settings);
    settings.flat_scatter_from = 0;
    const DemSolver by_entries(flat, flat_walls, materials, settings);
    PairContacts pairs;
    WallContacts wall_contacts;
    by_rows.contacts(pairs, wall_contacts);
    EXPECT_GT(pairs.size(), 2 * p.size()); // 403 among 168 spheres
    EXPECT_GT(wall_contacts.size(), 20u);  // the floor under the first layer
    EXPECT_GT(by_rows.neighbors().blocks().slots(), 100u);
    // A sphere's sum has at most a dozen terms of at most the largest contact force F: summed
    // in another order they differ by a few ulps of F (2^-52 F = 2e-16 F each), where an entry
    // lost, doubled or given to the wrong sphere would be off by a contact force.
    double largest_force = 0.0;
    double largest_torque = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        largest_force = std::max(largest_force, norm(rows.force[i]));
        largest_torque = std::max(largest_torque, norm(rows.torque[i]));
    }
    ASSERT_GT(largest_torque, 0.0);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_LT(norm(flat.force[i] - rows.force[i]), 1e-14 * largest_force) << "sphere " << i;
        EXPECT_LT(norm(flat.torque[i] - rows.torque[i]), 1e-14 * largest_torque) << "sphere " << i;
        differ += flat.force[i] == rows.force[i] ? 0 : 1;
    }
    EXPECT_GT(differ, 0u); // the two really sum in another order
}

TEST(Determinism, TheSkinChangesTheWorkNotTheResult) {
    // Without renumbering, a longer list only adds entries whose spheres are apart, and those
    // contribute exact zeros in the same summation order: the run must not change a bit, while
    // the grown skin (up to a radius while the spheres fly at ~0.5 m/s) rebuilds far less often.
    FallOptions fixed;
    fixed.skin = 1e-4; // 0.025 diameters, the dense-bed default
    fixed.max_skin = fixed.skin;
    fixed.sort_interval = 0;
    FallOptions grown = fixed;
    grown.max_skin = kDeterminismRadius;
    const State a = fall(fixed);
    const State b = fall(grown);
    EXPECT_LT(2 * b.builds, a.builds); // 74 against 316
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.velocity, b.velocity);
    EXPECT_EQ(a.angular_velocity, b.angular_velocity);
    EXPECT_EQ(a.pair_contacts, b.pair_contacts);
}

} // namespace
} // namespace tdem
