#include "tdem/neighbor/PairBlocks.hpp"

#include <cstdint>
#include <gtest/gtest.h>
#include <vector>

namespace tdem {
namespace {

TEST(PairBlocks, SizeDependsOnTheParticleCountOnly) {
    EXPECT_EQ(PairBlocks::blockSize(0), 512u);
    EXPECT_EQ(PairBlocks::blockSize(7500), 512u);    // 15 blocks
    EXPECT_EQ(PairBlocks::blockSize(100000), 1563u); // 64 blocks
}

TEST(PairBlocks, CrossEntriesGetSlotsInEntryOrderAndEachBlockItsIncomingSlots) {
    // 1100 particles: blocks [0, 512), [512, 1024), [1024, 1100). Rows of particles 0, 1, 600,
    // 1023 and 1030; every other row is empty.
    const std::size_t n = 1100;
    std::vector<std::uint32_t> row_start(n + 1, 0);
    std::vector<std::uint32_t> neighbor;
    auto row = [&](std::uint32_t i, std::vector<std::uint32_t> js) {
        neighbor.insert(neighbor.end(), js.begin(), js.end());
        for (std::size_t k = i + 1; k <= n; ++k) {
            row_start[k] = static_cast<std::uint32_t>(neighbor.size());
        }
    };
    row(0, {5, 700, 1050});  // 700 and 1050 cross: slots 0, 1
    row(1, {511, 512});      // 512 crosses: slot 2
    row(600, {601, 1024});   // 1024 crosses: slot 3
    row(1023, {1099});       // slot 4
    row(1030, {1031, 1099}); // last block: no cross entries
    PairBlocks blocks;
    blocks.build(row_start, neighbor, 0);

    ASSERT_EQ(blocks.count(), 3u);
    EXPECT_EQ(blocks.endParticle(2), n);
    EXPECT_EQ(blocks.reach(), 1050u); // row 0's last entry
    EXPECT_EQ(blocks.slotTarget(), (std::vector<std::uint32_t>{700, 1050, 512, 1024, 1099}));
    EXPECT_EQ(blocks.firstSlot(0), 0u);
    EXPECT_EQ(blocks.firstSlot(1), 3u);
    EXPECT_EQ(blocks.firstSlot(2), 5u);
    EXPECT_EQ(blocks.incomingBegin(0), blocks.incomingBegin(1)); // nothing aims at block 0
    const auto& incoming = blocks.incomingSlots();
    EXPECT_EQ(std::vector<std::uint32_t>(incoming.begin() + blocks.incomingBegin(1),
                                         incoming.begin() + blocks.incomingBegin(2)),
              (std::vector<std::uint32_t>{0, 2})); // 700 and 512
    EXPECT_EQ(std::vector<std::uint32_t>(incoming.begin() + blocks.incomingBegin(2),
                                         incoming.begin() + blocks.incomingBegin(3)),
              (std::vector<std::uint32_t>{1, 3, 4})); // 1050, 1024 and 1099
}

} // namespace
} // namespace tdem
