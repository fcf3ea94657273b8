#include "tdem/neighbor/CellGrid.hpp"

#include "tdem/core/Error.hpp"

#include <algorithm>
#include <cstdint>
#include <gtest/gtest.h>
#include <limits>
#include <random>
#include <vector>

namespace tdem {
namespace {

/// Checks CellGrid's contract on `points` against all pairs: each point's candidates hold itself,
/// no point twice, and every point closer than the requested cell size.
void expectCandidatesCoverCloserThan(const std::vector<Vec3>& points, double cell_size) {
    CellGrid grid;
    grid.build(points, cell_size);
    EXPECT_GE(grid.cellSize(), cell_size);
    std::vector<std::uint32_t> candidates;
    std::size_t close_pairs = 0;
    for (std::uint32_t i = 0; i < points.size(); ++i) {
        candidates.clear();
        grid.forEachCandidate(i, [&](std::uint32_t j) { candidates.push_back(j); });
        std::sort(candidates.begin(), candidates.end());
        ASSERT_EQ(std::adjacent_find(candidates.begin(), candidates.end()), candidates.end())
            << "point " << i << " sees a candidate twice";
        ASSERT_TRUE(std::binary_search(candidates.begin(), candidates.end(), i));
        for (std::uint32_t j = 0; j < points.size(); ++j) {
            if (j != i && norm2(points[i] - points[j]) < cell_size * cell_size) {
                ++close_pairs;
                ASSERT_TRUE(std::binary_search(candidates.begin(), candidates.end(), j))
                    << "pair " << i << ", " << j << " closer than the cell size is not a candidate";
            }
        }
    }
    // The configurations are built to have close pairs; a vacuous pass would hide a broken setup.
    EXPECT_GT(close_pairs, 0u);
}

std::vector<Vec3> randomPoints(std::size_t count, double side, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> coordinate(-0.5 * side, 0.5 * side);
    std::vector<Vec3> points(count);
    for (Vec3& p : points) {
        p = {coordinate(rng), coordinate(rng), coordinate(rng)};
    }
    return points;
}

TEST(CellGrid, CandidatesCoverRandomPoints) {
    expectCandidatesCoverCloserThan(randomPoints(800, 0.02, 1), 0.002);
    expectCandidatesCoverCloserThan(randomPoints(300, 0.02, 2), 0.0071);
}

TEST(CellGrid, CandidatesCoverPointsOnCellBoundaries) {
    // A lattice with the cell size as spacing puts points exactly on cell faces, and a second
    // lattice shifted by just under one cell puts pairs closer than the cell size across faces.
    const double s = 0.0044;
    std::vector<Vec3> points;
    for (int z = 0; z < 5; ++z) {
        for (int y = 0; y < 5; ++y) {
            for (int x = 0; x < 5; ++x) {
                const Vec3 p{x * s, y * s, z * s};
                points.push_back(p);
                points.push_back(p + Vec3{s * (1.0 - 1e-9), 0.0, 0.0});
                points.push_back(p + Vec3{0.0, s * (1.0 - 1e-6), s * 1e-4});
            }
        }
    }
    expectCandidatesCoverCloserThan(points, s);
}

TEST(CellGrid, StrayPointEnlargesCellsButStaysCorrect) {
    for (const double far : {0.5, 1e3, 1e7}) {
        std::vector<Vec3> points = randomPoints(400, 0.02, 3);
        points.push_back({far, -far, 0.5 * far});
        CellGrid grid;
        grid.build(points, 0.002);
        // The documented bound: at most ~4 cells per point, whatever the spread.
        EXPECT_LE(grid.cellCount(), 4 * points.size());
        expectCandidatesCoverCloserThan(points, 0.002);
    }
}

TEST(CellGrid, SinglePointAndEmptySet) {
    CellGrid grid;
    grid.build(std::vector<Vec3>{}, 1.0);
    EXPECT_EQ(grid.cellCount(), 1u);
    const std::vector<Vec3> one{{1.0, 2.0, 3.0}};
    grid.build(one, 1.0);
    std::vector<std::uint32_t> seen;
    grid.forEachCandidate(0, [&](std::uint32_t j) { seen.push_back(j); });
    EXPECT_EQ(seen, std::vector<std::uint32_t>{0});
}

TEST(CellGrid, RejectsBadInput) {
    CellGrid grid;
    const std::vector<Vec3> points{{0.0, 0.0, 0.0}};
    EXPECT_THROW(grid.build(points, 0.0), Error);
    EXPECT_THROW(grid.build(points, std::numeric_limits<double>::infinity()), Error);
    const std::vector<Vec3> bad{{0.0, std::numeric_limits<double>::quiet_NaN(), 0.0}};
    EXPECT_THROW(grid.build(bad, 1.0), Error);
}

// ENGINE BUG (CellGrid.cpp, build()): the cell of a point is floor((x - lo) / size) in rounded
// arithmetic, so two points closer than the cell size can land two cells apart when one sits a
// few ulps below a cell face and the other a few ulps below the next face. The x coordinates
// below were found by a random search near cell faces: the first point is the grid's lower
// corner, a lands in cell 1 and b in cell 3, yet b - a is below the cell size (checked below with
// the expression the searches use). Fix: pad the cell size by the rounding error of the
// coordinates, e.g. `double size = cell_size * (1 + 4 eps) + 8 eps max|coordinate|` in build().
TEST(CellGrid, RoundingAtCellFacesKeepsClosePairsAdjacent) {
    const double s = 0.0044;
    const double a = -0x1.5f99f97935046p-9;
    const double b = 0x1.c23b0d767182cp-10;
    const std::vector<Vec3> points{{-0x1.78423e788424p-7, 0.0, 0.0}, {a, 0.0, 0.0}, {b, 0.0, 0.0}};
    ASSERT_LT(norm2(points[2] - points[1]), s * s);
    expectCandidatesCoverCloserThan(points, s);
}

} // namespace
} // namespace tdem
