#pragma once

#include "tdem/neighbor/NeighborList.hpp"

#include <algorithm>
#include <cstdint>
#include <gtest/gtest.h>
#include <vector>

namespace tdem::test {

/// Checks list.blocks() against the rows, recomputed here entry by entry: blocks of
/// PairBlocks::blockSize(n) particles, a slot for each entry whose j lies beyond its row's block
/// (numbered in entry order), per block the slots aimed at it, ascending, and the largest j - i.
inline void expectBlocksMatch(const NeighborList& list) {
    const PairBlocks& blocks = list.blocks();
    const std::size_t n = list.row_start.size() - 1;
    const std::size_t size = PairBlocks::blockSize(n);
    ASSERT_EQ(blocks.size(), size);
    ASSERT_EQ(blocks.count(), (n + size - 1) / size);
    std::vector<std::uint32_t> targets;
    std::vector<std::vector<std::uint32_t>> incoming(blocks.count());
    std::uint32_t reach = 0;
    for (std::size_t b = 0; b < blocks.count(); ++b) {
        ASSERT_EQ(blocks.firstSlot(b), targets.size()) << "block " << b;
        for (std::size_t i = b * size; i < std::min(n, (b + 1) * size); ++i) {
            for (std::uint32_t e = list.row_start[i]; e < list.row_start[i + 1]; ++e) {
                const std::uint32_t j = list.neighbor[e];
                reach = std::max(reach, j - static_cast<std::uint32_t>(i));
                if (j / size != b) {
                    incoming[j / size].push_back(static_cast<std::uint32_t>(targets.size()));
                    targets.push_back(j);
                }
            }
        }
    }
    ASSERT_EQ(blocks.slotTarget(), targets);
    EXPECT_EQ(blocks.reach(), reach);
    for (std::size_t b = 0; b < blocks.count(); ++b) {
        const std::vector<std::uint32_t> got(
            blocks.incomingSlots().begin() + blocks.incomingBegin(b),
            blocks.incomingSlots().begin() + blocks.incomingBegin(b + 1));
        EXPECT_EQ(got, incoming[b]) << "slots aimed at block " << b;
    }
}

} // namespace tdem::test
