// Load balance and repeatability. The planes start far from the particles (all in one slab, the
// other ranks empty); the first redistribution moves them by the counts so that every rank holds
// its share within 10 %; a settling lattice then runs twice and gives the same bits.

#include "tdem/parallel/Balance.hpp"

#include "mpi/Distributed.hpp"

#include <gtest/gtest.h>

namespace tdem {
namespace {

constexpr double kLatticeSpacing = 0.001;
constexpr double kLatticeRadius = 0.0004;

/// 10 x 10 x 12 spheres, 1 mm apart, z from 1 mm, moving at 1 m/s in a repeating pattern of x and y
/// directions.
Particles latticeBed() {
    Particles p;
    for (int k = 0; k < 12; ++k) {
        for (int j = 0; j < 10; ++j) {
            for (int i = 0; i < 10; ++i) {
                const std::size_t n =
                    p.add(Vec3{i + 0.5, j + 0.5, k + 1.0} * kLatticeSpacing, kLatticeRadius);
                p.velocity[n] = Vec3{1.0 * ((i + k) % 3 - 1), 1.0 * ((j + k) % 3 - 1), 0.0};
            }
        }
    }
    return p;
}

Walls latticeContainer() {
    Walls walls;
    walls.walls.push_back({"bottom", PlaneWall{{0, 0, 0}, {0, 0, 1}, {}}, 0, {}});
    walls.walls.push_back({"x0", PlaneWall{{0, 0, 0}, {1, 0, 0}, {}}, 0, {}});
    walls.walls.push_back({"x1", PlaneWall{{0.01, 0, 0}, {-1, 0, 0}, {}}, 0, {}});
    walls.walls.push_back({"y0", PlaneWall{{0, 0, 0}, {0, 1, 0}, {}}, 0, {}});
    walls.walls.push_back({"y1", PlaneWall{{0, 0.01, 0}, {0, -1, 0}, {}}, 0, {}});
    return walls;
}

/// The planes of the chosen shape bunched near the low corner: one rank holds every particle.
DomainGrid lopsidedGrid(const Particles& bed, int ranks) {
    DomainGrid grid = decompositionFor(bed, ranks, std::nullopt, 0.001);
    return {grid.shape(), Vec3{-0.1, -0.1, -0.1}, Vec3{-0.05, -0.05, -0.05}};
}

TEST(MpiBalance, ThePlanesMoveSoThatEveryRankHoldsItsShareWithinTenPercent) {
    const Communicator comm;
    const Particles bed = latticeBed();
    DistributedDem run(bed, latticeContainer(), {Material{}},
                       test::smallBedSettings(kLatticeRadius), lopsidedGrid(bed, comm.size()));
    const Particles& p = run.particles();
    const std::vector<std::uint64_t> counts = rankCounts(
        run.exchange().grid(), comm, std::span<const Vec3>(p.position.data(), p.localCount()));
    EXPECT_LE(imbalance(counts), 1.10) << run.exchange().grid().describe();
    EXPECT_EQ(counts[static_cast<std::size_t>(comm.rank())], p.localCount());
    EXPECT_EQ(test::totalOver(comm, p.localCount()), bed.size());
    if (comm.size() > 1) {
        EXPECT_EQ(run.exchange().statistics().balances, 1u);
    }
}

TEST(MpiBalance, ASettlingBedRunTwiceGivesTheSameBits) {
    const Communicator comm;
    const Particles bed = latticeBed();
    Particles first;
    for (int attempt = 0; attempt < 2; ++attempt) {
        DistributedDem run(bed, latticeContainer(), {Material{}},
                           test::smallBedSettings(kLatticeRadius), lopsidedGrid(bed, comm.size()));
        run.solver().run(1500);
        const Particles whole = test::everyParticle(run.particles(), comm);
        EXPECT_EQ(whole.size(), bed.size());
        if (attempt == 0) {
            first = whole;
            EXPECT_GT(run.solver().neighbors().builds(), 2u); // the bed moved: rebuilds came
            continue;
        }
        EXPECT_TRUE(whole.position == first.position);
        EXPECT_TRUE(whole.velocity == first.velocity);
        EXPECT_TRUE(whole.angular_velocity == first.angular_velocity);
    }
}

} // namespace
} // namespace tdem
