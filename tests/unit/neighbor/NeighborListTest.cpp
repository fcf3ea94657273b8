#include "tdem/neighbor/NeighborList.hpp"

#include "BlockCheck.hpp"
#include "BruteForce.hpp"
#include "SingleThreadScope.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/geometry/Wall.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <random>
#include <vector>

namespace tdem {
namespace {

using test::Pair;

constexpr double kListContainerRadius = 0.008;
constexpr double kPlateHeight = 0.016;

/// Gap between a sphere's surface and each wall of cylinderContainer(kContainerRadius, plate),
/// written out from the geometry (bottom z = 0, side r = Rc, plate z = plate_z) rather than
/// through Wall::contact.
std::array<double, 3> wallGaps(const Vec3& x, double radius, double plate_z) {
    return {x.z - radius, kListContainerRadius - std::sqrt(x.x * x.x + x.y * x.y) - radius,
            plate_z - x.z - radius};
}

double plateHeight(const Walls& walls) {
    return std::get<PlaneWall>(walls.walls[*walls.find("plate")].shape).point.z;
}

/// Spheres at random inside the container, polydisperse; the last one is far outside.
Particles containerCloud(std::size_t count, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> height(0.0, kPlateHeight);
    std::uniform_real_distribution<double> size(0.0005, 0.0015);
    Particles p;
    while (p.size() + 1 < count) {
        const double x = kListContainerRadius * unit(rng);
        const double y = kListContainerRadius * unit(rng);
        if (x * x + y * y < kListContainerRadius * kListContainerRadius) {
            p.add({x, y, height(rng)}, size(rng));
        }
    }
    p.add({0.5, -0.2, 1.0}, 0.001);
    return p;
}

std::vector<Pair> listedPairs(const NeighborList& list) {
    std::vector<Pair> pairs;
    for (std::uint32_t i = 0; i + 1 < list.row_start.size(); ++i) {
        for (std::uint32_t e = list.row_start[i]; e < list.row_start[i + 1]; ++e) {
            pairs.emplace_back(i, list.neighbor[e]);
        }
    }
    return pairs;
}

/// The full contract of a freshly built list: pairs, row order, transpose and wall entries.
void expectMatchesBruteForce(const NeighborList& list, const Particles& p, const Walls& walls,
                             double skin) {
    const std::size_t n = p.size();
    ASSERT_EQ(list.row_start.size(), n + 1);
    ASSERT_EQ(list.history.size(), list.neighbor.size());
    for (std::size_t i = 0; i < n; ++i) {
        for (std::uint32_t e = list.row_start[i]; e < list.row_start[i + 1]; ++e) {
            ASSERT_GT(list.neighbor[e], i);
            if (e > list.row_start[i]) {
                ASSERT_LT(list.neighbor[e - 1], list.neighbor[e])
                    << "row " << i << " not ascending";
            }
        }
    }
    EXPECT_EQ(listedPairs(list), test::bruteForcePairs(p, skin));

    test::expectBlocksMatch(list);

    ASSERT_EQ(list.walls.size(), walls.size());
    const double plate_z = plateHeight(walls);
    for (std::size_t w = 0; w < walls.size(); ++w) {
        std::vector<std::uint32_t> expected;
        for (std::uint32_t i = 0; i < n; ++i) {
            if (wallGaps(p.position[i], p.radius[i], plate_z)[w] < skin) {
                expected.push_back(i);
            }
        }
        EXPECT_EQ(list.walls[w].particle, expected) << "wall " << walls.walls[w].name;
        EXPECT_EQ(list.walls[w].history.size(), expected.size());
    }
}

TEST(NeighborList, BuildMatchesBruteForcePolydisperseWithStray) {
    for (const std::uint64_t seed : {11u, 12u, 13u}) {
        const Particles p = containerCloud(500, seed);
        const Walls walls = cylinderContainer(kListContainerRadius, kPlateHeight);
        NeighborList list;
        list.build(p, walls, 0.0003);
        expectMatchesBruteForce(list, p, walls, 0.0003);
        EXPECT_GT(list.pairEntries(), 500u); // dense enough to mean something
        for (const auto& w : list.walls) {
            EXPECT_FALSE(w.particle.empty());
        }
    }
}

TEST(NeighborList, BuildMatchesBruteForceOnCellBoundaries) {
    // Equal spheres: the grid's cell is 2R + skin, exactly the pair cutoff, so a lattice of that
    // spacing puts every particle on a cell face and every lattice pair exactly at the cutoff
    // (not listed: the criterion is strict). Copies shifted by just under one cell make pairs
    // just inside the cutoff across faces.
    const double radius = 0.0005;
    const double skin = 0.0001;
    const double s = 2.0 * radius + skin;
    Particles p;
    for (int z = 0; z < 6; ++z) {
        for (int y = -3; y < 3; ++y) {
            for (int x = -3; x < 3; ++x) {
                const Vec3 c{x * s, y * s, 0.001 + z * s};
                p.add(c, radius);
                p.add(c + Vec3{s * (1.0 - 1e-10), 0.0, 0.0}, radius);
                p.add(c + Vec3{0.0, 0.5 * s, s * (1.0 - 1e-7)}, radius);
            }
        }
    }
    const Walls walls = cylinderContainer(kListContainerRadius, kPlateHeight);
    NeighborList list;
    list.build(p, walls, skin);
    expectMatchesBruteForce(list, p, walls, skin);
}

TEST(NeighborList, RejectsNonPositiveSkin) {
    const Particles p = containerCloud(10, 1);
    NeighborList list;
    EXPECT_THROW(list.build(p, Walls{}, 0.0), Error);
}

TEST(NeighborList, NeedsRebuildExactlyWhenItsGuaranteeCouldBreak) {
    // Random walk of every particle plus a descending plate, each step reported to the list as
    // its largest particle step. Between rebuilds the list must hold every pair closer than
    // R_i + R_j + skin - 2 max_move and every particle closer than skin - max_move - plate_move
    // to a wall (triangle inequality; this includes every touching contact), where max_move is
    // the sum of the steps' largest moves (which bounds every displacement, checked), and
    // needsRebuild() must say true exactly when 2 max_move > skin or max_move + plate_move >
    // skin.
    const test::SingleThreadScope serial;
    Particles p = containerCloud(300, 21);
    Walls walls = cylinderContainer(kListContainerRadius, kPlateHeight);
    const double skin = 0.0002;
    const double dt = 1.0;
    std::get<PlaneWall>(walls.walls[2].shape).velocity = {0.0, 0.0, -0.02 * skin / dt};
    NeighborList list;
    list.build(p, walls, skin);
    std::vector<Vec3> reference = p.position;
    double reference_plate = plateHeight(walls);

    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> step(-0.03 * skin, 0.03 * skin);
    // Rounding margin for the triangle inequality on millimetre coordinates.
    const double margin = 1e-15;
    std::size_t checked_steps = 0;
    std::size_t touching_checked = 0;
    double max_move = 0.0;
    for (int s = 0; s < 400; ++s) {
        double largest_step2 = 0.0;
        for (std::size_t i = 0; i + 1 < p.size(); ++i) {
            const Vec3 move{step(rng), step(rng), step(rng)};
            p.position[i] += move;
            largest_step2 = std::max(largest_step2, norm2(move));
        }
        walls.move(dt);
        list.addStep(std::sqrt(largest_step2));
        max_move += std::sqrt(largest_step2);
        for (std::size_t i = 0; i < p.size(); ++i) {
            ASSERT_LE(norm(p.position[i] - reference[i]), list.moved()) << "step " << s;
        }
        EXPECT_NEAR(list.moved(), max_move, 1e-10 * max_move); // the rounding allowance only
        const double plate_move = std::abs(plateHeight(walls) - reference_plate);
        const bool must_rebuild = 2.0 * max_move > skin || max_move + plate_move > skin;
        ASSERT_EQ(list.needsRebuild(p.size(), walls), must_rebuild) << "step " << s;
        if (must_rebuild) {
            list.build(p, walls, skin);
            expectMatchesBruteForce(list, p, walls, skin);
            EXPECT_EQ(list.moved(), 0.0);
            reference = p.position;
            reference_plate = plateHeight(walls);
            max_move = 0.0;
            continue;
        }
        ++checked_steps;
        const std::vector<Pair> listed = listedPairs(list);
        for (std::uint32_t i = 0; i < p.size(); ++i) {
            for (std::uint32_t j = i + 1; j < p.size(); ++j) {
                const double reach = p.radius[i] + p.radius[j];
                const double d = norm(p.position[i] - p.position[j]);
                if (d < reach + skin - 2.0 * max_move - margin) {
                    touching_checked += d < reach ? 1 : 0;
                    ASSERT_TRUE(std::binary_search(listed.begin(), listed.end(), Pair{i, j}))
                        << "step " << s << ": pair " << i << ", " << j << " at gap " << d - reach;
                }
            }
        }
        const double plate_z = plateHeight(walls);
        for (std::size_t w = 0; w < walls.size(); ++w) {
            const double wall_move = w == 2 ? plate_move : 0.0;
            const auto& entries = list.walls[w].particle;
            for (std::uint32_t i = 0; i < p.size(); ++i) {
                const double gap = wallGaps(p.position[i], p.radius[i], plate_z)[w];
                if (gap < skin - max_move - wall_move - margin) {
                    ASSERT_TRUE(std::binary_search(entries.begin(), entries.end(), i))
                        << "step " << s << ": particle " << i << " near wall " << w;
                }
            }
        }
    }
    // Both branches must have been exercised many times.
    EXPECT_GT(list.builds(), 5u);
    EXPECT_GT(checked_steps, 200u);
    EXPECT_GT(touching_checked, 1000u);
}

TEST(NeighborList, NeedsRebuildWhenParticleCountChanges) {
    Particles p = containerCloud(50, 3);
    const Walls walls = cylinderContainer(kListContainerRadius, kPlateHeight);
    NeighborList list;
    list.build(p, walls, 0.0002);
    EXPECT_FALSE(list.needsRebuild(p.size(), walls));
    p.add({0.0, 0.0, 0.005}, 0.001);
    EXPECT_TRUE(list.needsRebuild(p.size(), walls));
}

TEST(NeighborList, RebuildCarriesHistoryOfPairsStillListed) {
    Particles p = containerCloud(400, 31);
    const Walls walls = cylinderContainer(kListContainerRadius, kPlateHeight);
    const double skin = 0.0003;
    NeighborList list;
    list.build(p, walls, skin);
    // A history that names its pair, so a value carried to the wrong entry is caught.
    auto pair_history = [](std::uint32_t i, std::uint32_t j) {
        return TangentialHistory{{static_cast<double>(i), static_cast<double>(j), 1.0}, 1e-6 * j};
    };
    auto wall_history = [](std::uint32_t i, std::size_t w) {
        return TangentialHistory{{static_cast<double>(i), static_cast<double>(w), 2.0}, 1e-6 * i};
    };
    auto same = [](const TangentialHistory& a, const TangentialHistory& b) {
        return a.spring_force == b.spring_force && a.overlap == b.overlap;
    };
    const std::vector<Pair> before = listedPairs(list);
    for (std::size_t e = 0; e < before.size(); ++e) {
        list.history[e] = pair_history(before[e].first, before[e].second);
    }
    std::vector<std::vector<std::uint32_t>> wall_before(walls.size());
    for (std::size_t w = 0; w < walls.size(); ++w) {
        wall_before[w] = list.walls[w].particle;
        for (std::size_t k = 0; k < wall_before[w].size(); ++k) {
            list.walls[w].history[k] = wall_history(wall_before[w][k], w);
        }
    }

    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> kick(-skin, skin);
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
        p.position[i] += Vec3{kick(rng), kick(rng), kick(rng)};
    }
    list.build(p, walls, skin);
    expectMatchesBruteForce(list, p, walls, skin);

    const std::vector<Pair> after = listedPairs(list);
    std::size_t carried = 0;
    std::size_t fresh = 0;
    for (std::size_t e = 0; e < after.size(); ++e) {
        const auto [i, j] = after[e];
        if (std::binary_search(before.begin(), before.end(), after[e])) {
            ++carried;
            EXPECT_TRUE(same(list.history[e], pair_history(i, j))) << "pair " << i << ", " << j;
        } else {
            ++fresh;
            EXPECT_TRUE(same(list.history[e], {})) << "new pair " << i << ", " << j;
        }
    }
    std::size_t wall_carried = 0;
    std::size_t wall_fresh = 0;
    for (std::size_t w = 0; w < walls.size(); ++w) {
        const auto& entries = list.walls[w];
        for (std::size_t k = 0; k < entries.particle.size(); ++k) {
            const std::uint32_t i = entries.particle[k];
            if (std::binary_search(wall_before[w].begin(), wall_before[w].end(), i)) {
                ++wall_carried;
                EXPECT_TRUE(same(entries.history[k], wall_history(i, w)));
            } else {
                ++wall_fresh;
                EXPECT_TRUE(same(entries.history[k], {}));
            }
        }
    }
    // The perturbation must have kept, dropped and added pairs for the test to mean anything.
    const std::size_t dropped = before.size() - carried;
    EXPECT_GT(carried, 100u);
    EXPECT_GT(fresh, 10u);
    EXPECT_GT(dropped, 10u);
    EXPECT_GT(wall_carried, 10u);
    EXPECT_GT(wall_fresh, 0u);
}

// ENGINE BUG (the CellGrid rounding, see CellGridTest): with equal spheres the grid's cell equals
// the pair cutoff 2R + skin, so a pair just inside the cutoff can be missed. Coordinates from a
// random search near cell faces; the first particle fixes the grid's lower corner.
TEST(NeighborList, RoundingAtCellFacesKeepsPairsJustInsideCutoff) {
    const double radius = 0.002;
    const double skin = 0.0004;
    Particles p;
    p.add({-0x1.78423e788424p-7, 0.0, 0.01}, radius);
    p.add({-0x1.5f99f97935046p-9, 0.0, 0.01}, radius);
    p.add({0x1.c23b0d767182cp-10, 0.0, 0.01}, radius);
    NeighborList list;
    list.build(p, Walls{}, skin);
    ASSERT_EQ(test::bruteForcePairs(p, skin), (std::vector<Pair>{{1, 2}}));
    EXPECT_EQ(listedPairs(list), (std::vector<Pair>{{1, 2}}));
}

} // namespace
} // namespace tdem
