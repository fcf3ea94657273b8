#include "../neighbor/BlockCheck.hpp"
#include "../neighbor/SingleThreadScope.hpp"
#include "tdem/geometry/Wall.hpp"
#include "tdem/solver/DemSolver.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <map>
#include <omp.h>
#include <random>
#include <tuple>
#include <vector>

namespace tdem {
namespace {

constexpr double kSortRadius = 1e-3;

std::vector<Material> softGlass() {
    Material m;
    m.youngs_modulus = 1e7; // t_R ~ 8e-5 s: a few hundred steps are several collisions
    return {m};
}

/// A 6 x 6 x 8 lattice (gaps of 0.2 R) in a cylinder, added in shuffled order so that storage
/// order is random in space, with random velocities: grains collide within a few dozen steps.
Particles shuffledLattice(double speed) {
    std::vector<Vec3> points;
    const double spacing = 2.2 * kSortRadius;
    for (int z = 0; z < 8; ++z) {
        for (int y = 0; y < 6; ++y) {
            for (int x = 0; x < 6; ++x) {
                points.push_back(
                    {(x - 2.5) * spacing, (y - 2.5) * spacing, kSortRadius * 1.1 + z * spacing});
            }
        }
    }
    std::mt19937_64 rng(7);
    std::shuffle(points.begin(), points.end(), rng);
    std::uniform_real_distribution<double> u(-speed, speed);
    Particles p;
    for (const Vec3& x : points) {
        const std::size_t i = p.add(x, kSortRadius);
        p.velocity[i] = {u(rng), u(rng), u(rng)};
    }
    return p;
}

DemSettings sortSettings(std::size_t sort_interval) {
    DemSettings s;
    s.dt = 0.2 * rayleighTime(softGlass()[0], kSortRadius);
    s.parallel_threshold = 0; // sorting applies to beds that run parallel
    s.sort_interval = sort_interval;
    return s;
}

bool sameBitsAfterSort(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}
bool sameBitsAfterSort(const Vec3& a, const Vec3& b) {
    return sameBitsAfterSort(a.x, b.x) && sameBitsAfterSort(a.y, b.y) &&
           sameBitsAfterSort(a.z, b.z);
}

/// The solver's state keyed by particle id: what must survive a relabelling unchanged.
struct StateById {
    std::map<std::uint32_t, std::vector<double>> particle; ///< every double array, in order
    /// (id of the row's particle, id of the neighbour) -> spring force on the first, overlap
    std::map<std::pair<std::uint32_t, std::uint32_t>, TangentialHistory> pair;
    std::map<std::pair<std::size_t, std::uint32_t>, TangentialHistory> wall; ///< (wall, id)
};

StateById stateById(const DemSolver& solver) {
    const Particles& p = solver.particles();
    const NeighborList& list = solver.neighbors();
    StateById s;
    for (std::size_t i = 0; i < p.size(); ++i) {
        std::vector<double>& values = s.particle[p.id[i]];
        values.push_back(p.material[i]);
        for (const Vec3* v :
             {&p.position[i], &p.velocity[i], &p.angular_velocity[i], &p.force[i], &p.torque[i]}) {
            values.insert(values.end(), {v->x, v->y, v->z});
        }
        values.insert(values.end(), {p.radius[i], p.temperature[i], p.heat_source[i],
                                     p.inv_inertia[i], p.heatCapacityOf(i), p.heat_flow[i]});
    }
    for (std::uint32_t i = 0; i + 1 < list.row_start.size(); ++i) {
        for (std::uint32_t e = list.row_start[i]; e < list.row_start[i + 1]; ++e) {
            const std::uint32_t j = list.neighbor[e];
            // Key by ascending id so both orientations meet; the spring is the force on the
            // smaller id.
            TangentialHistory h = list.history[e];
            if (p.id[j] < p.id[i]) {
                h.spring_force = -h.spring_force;
            }
            s.pair[{std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])}] = h;
        }
    }
    for (std::size_t w = 0; w < list.walls.size(); ++w) {
        for (std::size_t k = 0; k < list.walls[w].particle.size(); ++k) {
            s.wall[{w, p.id[list.walls[w].particle[k]]}] = list.walls[w].history[k];
        }
    }
    return s;
}

TEST(SpatialSort, IsAPureRelabellingHistoriesIncluded) {
    const test::SingleThreadScope serial;
    Particles p = shuffledLattice(0.3);
    Walls walls = cylinderContainer(0.01, std::nullopt);
    DemSolver solver(p, walls, softGlass(), sortSettings(0));
    solver.run(300); // unsorted, so the sort below has grains far out of order
    const StateById before = stateById(solver);
    // Pairs whose order the sort reverses, with a spring: the negation must be exercised.
    std::vector<std::uint32_t> old_ids = p.id;
    solver.sortParticles();
    std::vector<std::uint32_t> old_index_of(p.size());
    for (std::uint32_t k = 0; k < old_ids.size(); ++k) {
        old_index_of[old_ids[k]] = k;
    }
    std::size_t flipped_springs = 0;
    std::size_t moved = 0;
    const NeighborList& list = solver.neighbors();
    for (std::uint32_t i = 0; i < p.size(); ++i) {
        moved += p.id[i] != old_ids[i] ? 1 : 0;
        for (std::uint32_t e = list.row_start[i]; e < list.row_start[i + 1]; ++e) {
            const std::uint32_t j = list.neighbor[e];
            ASSERT_GT(j, i); // still a half list
            const bool reversed = old_index_of[p.id[j]] < old_index_of[p.id[i]];
            flipped_springs += reversed && norm2(list.history[e].spring_force) > 0.0 ? 1 : 0;
        }
    }
    EXPECT_GT(moved, p.size() / 2);
    EXPECT_GT(flipped_springs, 0u);

    const StateById after = stateById(solver);
    ASSERT_EQ(after.particle.size(), before.particle.size());
    for (const auto& [id, values] : before.particle) {
        const std::vector<double>& now = after.particle.at(id);
        for (std::size_t k = 0; k < values.size(); ++k) {
            EXPECT_TRUE(sameBitsAfterSort(now[k], values[k])) << "id " << id << " value " << k;
        }
    }
    ASSERT_EQ(after.pair.size(), before.pair.size());
    for (const auto& [key, h] : before.pair) {
        ASSERT_EQ(after.pair.count(key), 1u);
        const TangentialHistory& now = after.pair.at(key);
        EXPECT_TRUE(sameBitsAfterSort(now.spring_force, h.spring_force) &&
                    sameBitsAfterSort(now.overlap, h.overlap));
    }
    ASSERT_EQ(after.wall.size(), before.wall.size());
    for (const auto& [key, h] : before.wall) {
        const TangentialHistory& now = after.wall.at(key);
        EXPECT_TRUE(sameBitsAfterSort(now.spring_force, h.spring_force) &&
                    sameBitsAfterSort(now.overlap, h.overlap));
    }
    // The blocks follow the new rows and the wall lists stay ascending (the sums' order
    // depends on both).
    test::expectBlocksMatch(list);
    for (const NeighborList::WallEntries& entries : list.walls) {
        EXPECT_TRUE(std::is_sorted(entries.particle.begin(), entries.particle.end()));
    }
}

/// Runs the lattice with sorting at every rebuild on `threads` threads; the final state by id.
StateById sortedRun(int threads, std::size_t& builds) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    Particles p = shuffledLattice(0.3);
    Walls walls = cylinderContainer(0.01, std::nullopt);
    DemSolver solver(p, walls, softGlass(), sortSettings(1));
    solver.run(200);
    omp_set_num_threads(saved);
    builds = solver.neighbors().builds();
    return stateById(solver);
}

TEST(SpatialSort, OneAndTwoThreadsAgreeBitwise) {
    std::size_t builds_1 = 0;
    std::size_t builds_2 = 0;
    const StateById one = sortedRun(1, builds_1);
    const StateById two = sortedRun(2, builds_2);
    EXPECT_GT(builds_1, 3u); // several sorts and rebuilds happened on the way
    EXPECT_EQ(builds_1, builds_2);
    for (const auto& [id, values] : one.particle) {
        const std::vector<double>& other = two.particle.at(id);
        for (std::size_t k = 0; k < values.size(); ++k) {
            EXPECT_TRUE(sameBitsAfterSort(other[k], values[k])) << "id " << id << " value " << k;
        }
    }
    EXPECT_EQ(one.pair.size(), two.pair.size());
}

TEST(SpatialSort, SettlingPhysicsMatchesTheUnsortedRun) {
    // A 4 x 4 x 5 block of spheres, pressed together sideways (overlap 0.01 R) and stacked, falls 1
    // R onto the floor while sliding, with small random velocities. Sorting changes only the order
    // of each particle's force sum (up to 6 pairs and a wall) and which particle of a pair is
    // first; both runs rebuild (and the sorted one sorts) ~50 times.
    const test::SingleThreadScope serial;
    auto run = [](std::size_t sort_interval, std::size_t& builds) {
        std::vector<Vec3> points;
        const double lateral = 1.99 * kSortRadius;
        for (int z = 0; z < 5; ++z) {
            for (int y = 0; y < 4; ++y) {
                for (int x = 0; x < 4; ++x) {
                    points.push_back({(x - 1.5) * lateral, (y - 1.5) * lateral,
                                      3.0 * kSortRadius + z * 2.0 * kSortRadius});
                }
            }
        }
        std::mt19937_64 rng(11);
        std::shuffle(points.begin(), points.end(), rng);
        std::uniform_real_distribution<double> u(-0.01, 0.01);
        Particles p;
        for (const Vec3& x : points) {
            const std::size_t i = p.add(x, kSortRadius);
            p.velocity[i] = {0.05 + u(rng), 0.02 + u(rng), u(rng)};
        }
        Walls walls = cylinderContainer(0.02, std::nullopt);
        DemSolver solver(p, walls, softGlass(), sortSettings(sort_interval));
        solver.run(1500);
        builds = solver.neighbors().builds();
        std::map<std::uint32_t, Vec3> position;
        for (std::size_t i = 0; i < p.size(); ++i) {
            position[p.id[i]] = p.position[i];
        }
        const double energy =
            p.kineticEnergy() + solver.gravitationalEnergy() + solver.elasticEnergy();
        return std::make_tuple(position, energy, std::vector<std::uint32_t>(p.id));
    };
    std::size_t builds_plain = 0;
    std::size_t builds_sorted = 0;
    const auto [plain, energy_plain, ids_plain] = run(0, builds_plain);
    const auto [sorted, energy_sorted, ids_sorted] = run(1, builds_sorted);
    EXPECT_GT(builds_sorted, 2u);
    EXPECT_NE(ids_plain, ids_sorted); // the sorted run did renumber
    // Measured: positions differ by 2.4e-15 m (1e-12 R), the energy by 5e-15 of itself, after
    // 1500 steps (25 ms, the block has landed and bounced). The bounds are ~400x and ~200x
    // that, still far below any physical difference (a wrong history sign moves grains by um).
    for (const auto& [id, x] : plain) {
        const Vec3& y = sorted.at(id);
        EXPECT_NEAR(y.x, x.x, 1e-12);
        EXPECT_NEAR(y.y, x.y, 1e-12);
        EXPECT_NEAR(y.z, x.z, 1e-12);
    }
    EXPECT_NEAR(energy_sorted, energy_plain, 1e-12 * std::abs(energy_plain));
}

} // namespace
} // namespace tdem
