#include "tdem/solver/BlockRange.hpp"

#include <cstdint>
#include <gtest/gtest.h>
#include <thread>
#include <vector>

namespace tdem {
namespace {

TEST(BlockRange, OwnerTakesFromTheFrontHelpersFromTheBack) {
    BlockRange range;
    range.reset(3, 7);
    std::uint32_t b = 0;
    ASSERT_TRUE(range.takeFront(b));
    EXPECT_EQ(b, 3u);
    ASSERT_TRUE(range.takeBack(b));
    EXPECT_EQ(b, 6u);
    EXPECT_EQ(range.left(), 2u);
    ASSERT_TRUE(range.takeFront(b));
    EXPECT_EQ(b, 4u);
    ASSERT_TRUE(range.takeBack(b));
    EXPECT_EQ(b, 5u);
    EXPECT_EQ(range.left(), 0u);
    EXPECT_FALSE(range.takeFront(b));
    EXPECT_FALSE(range.takeBack(b));
    range.reset(0, 0);
    EXPECT_FALSE(range.takeFront(b));
}

TEST(BlockRange, TwoThreadsTakingFromBothEndsTakeEveryBlockOnce) {
    // Both ends race for the same word the whole time: a take that raced wrongly shows as a
    // block taken twice or never.
    constexpr std::uint32_t kBlocks = 200'000;
    BlockRange range;
    range.reset(0, kBlocks);
    std::vector<std::uint32_t> by_front;
    std::vector<std::uint32_t> by_back;
    std::thread front([&] {
        std::uint32_t b = 0;
        while (range.takeFront(b)) {
            by_front.push_back(b);
        }
    });
    std::thread back([&] {
        std::uint32_t b = 0;
        while (range.takeBack(b)) {
            by_back.push_back(b);
        }
    });
    front.join();
    back.join();
    std::vector<int> taken(kBlocks, 0);
    for (const std::uint32_t b : by_front) {
        ++taken[b];
    }
    for (const std::uint32_t b : by_back) {
        ++taken[b];
    }
    for (std::uint32_t b = 0; b < kBlocks; ++b) {
        ASSERT_EQ(taken[b], 1) << "block " << b;
    }
    // Each end took a run from its side, in order.
    for (std::size_t k = 0; k < by_front.size(); ++k) {
        ASSERT_EQ(by_front[k], k);
    }
    for (std::size_t k = 0; k < by_back.size(); ++k) {
        ASSERT_EQ(by_back[k], kBlocks - 1 - k);
    }
}

} // namespace
} // namespace tdem
