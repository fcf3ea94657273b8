#include "tdem/thermal/WallPath.hpp"

#include "tdem/core/Error.hpp"

#include <cstdint>
#include <gtest/gtest.h>
#include <vector>

namespace tdem {
namespace {

constexpr std::uint16_t kFloor = 0;
constexpr std::uint16_t kSide = 1; // an adiabatic wall: touching it is no path
constexpr std::uint16_t kPlate = 2;

/// A contact network as ConductanceGraph holds it.
struct Network {
    std::size_t spheres = 0;
    std::vector<std::uint32_t> first;
    std::vector<std::uint32_t> second;
    std::vector<std::uint32_t> wall_particle;
    std::vector<std::uint16_t> wall;

    void pair(std::uint32_t i, std::uint32_t j) {
        first.push_back(i);
        second.push_back(j);
    }
    void touch(std::uint32_t p, std::uint16_t w) {
        wall_particle.push_back(p);
        wall.push_back(w);
    }
    WallPath path() const {
        return wallPath(spheres, first, second, wall_particle, wall, kFloor, kPlate);
    }
};

/// Spheres 0..n-1 stacked, k touching k+1, except below `gap` (no pair gap-1 / gap); 0 on the
/// floor, n-1 under the plate, every sphere touching the side wall.
Network column(std::uint32_t n, std::uint32_t gap) {
    Network net;
    net.spheres = n;
    for (std::uint32_t k = 0; k + 1 < n; ++k) {
        if (k + 1 != gap) {
            net.pair(k, k + 1);
        }
        net.touch(k, kSide);
    }
    net.touch(n - 1, kSide);
    net.touch(0, kFloor);
    net.touch(n - 1, kPlate);
    return net;
}

TEST(WallPath, AChainFromFloorToPlateConnectsEverySphereOfIt) {
    const WallPath path = column(5, 0).path();
    EXPECT_EQ(path.touching_first, 1u);
    EXPECT_EQ(path.touching_second, 1u);
    EXPECT_EQ(path.connected, 5u);
    EXPECT_TRUE(path.exists());
}

TEST(WallPath, AGapInTheChainLeavesNoPathWithTheCounts) {
    for (std::uint32_t gap = 1; gap < 5; ++gap) {
        const WallPath path = column(5, gap).path();
        EXPECT_EQ(path.touching_first, 1u) << gap;
        EXPECT_EQ(path.touching_second, 1u) << gap;
        EXPECT_EQ(path.connected, 0u) << gap;
        EXPECT_FALSE(path.exists()) << gap;
    }
}

// The bed: a layer on the floor, all touching each other, and one floating sphere that
// the plate touches. Then a second sphere bridging the floating one to the layer closes the path.
TEST(WallPath, APlateOnAFloatingSphereIsNoPathUntilItIsBridged) {
    Network net;
    net.spheres = 6;
    for (std::uint32_t k = 0; k < 4; ++k) {
        net.touch(k, kFloor);
        if (k > 0) {
            net.pair(k - 1, k);
        }
    }
    net.touch(4, kPlate);
    WallPath path = net.path();
    EXPECT_EQ(path.touching_first, 4u);
    EXPECT_EQ(path.touching_second, 1u);
    EXPECT_EQ(path.connected, 0u);

    net.pair(5, 4); // links in either order
    net.pair(2, 5);
    path = net.path();
    EXPECT_EQ(path.touching_first, 4u);
    EXPECT_EQ(path.touching_second, 1u);
    EXPECT_EQ(path.connected, 6u);
}

// Only the spheres of a bridging part count as connected; a part touching one wall does not.
TEST(WallPath, CountsOnlyTheSpheresOfTheBridgingParts) {
    Network net = column(3, 0);
    net.spheres = 6;
    net.pair(3, 4); // 3-4 on the floor only
    net.touch(3, kFloor);
    // 5 floats
    const WallPath path = net.path();
    EXPECT_EQ(path.touching_first, 2u);
    EXPECT_EQ(path.touching_second, 1u);
    EXPECT_EQ(path.connected, 3u);
}

TEST(WallPath, NoSpheresNoPath) {
    const WallPath path = Network{}.path();
    EXPECT_EQ(path.touching_first + path.touching_second + path.connected, 0u);
    EXPECT_FALSE(path.exists());
}

TEST(WallPath, ALinkBeyondTheSpheresIsAnError) {
    Network net = column(3, 0);
    net.pair(1, 3);
    EXPECT_THROW(net.path(), Error);
}

} // namespace
} // namespace tdem
