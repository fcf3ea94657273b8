#include "tdem/io/Numbers.hpp"

#include <gtest/gtest.h>

namespace tdem {
namespace {

TEST(Numbers, ParsesWholeTextWithBlanksAndOnePlus) {
    EXPECT_EQ(parseDouble(" +1.5e-3\r"), 1.5e-3);
    EXPECT_EQ(parseDouble("-0.25"), -0.25);
    EXPECT_EQ(parseInteger("\t+42 "), 42);
    EXPECT_EQ(parseInteger("-7"), -7);
    for (const char* bad : {"", " ", "+", "1.5x", "0x10", "1,5", "1 2", "e3"}) {
        EXPECT_FALSE(parseDouble(bad)) << "'" << bad << "'";
    }
    for (const char* bad : {"", "+", "3.0", "1e3", "12a"}) {
        EXPECT_FALSE(parseInteger(bad)) << "'" << bad << "'";
    }
}

// A '+' is a sign, so a second sign after it makes the text no number (it once read as -1).
TEST(Numbers, PlusFollowedByASignIsNotANumber) {
    for (const char* bad : {"+-1", "+-0.5", "++1", "+ -1"}) {
        EXPECT_FALSE(parseDouble(bad)) << "'" << bad << "'";
        EXPECT_FALSE(parseInteger(bad)) << "'" << bad << "'";
    }
}

} // namespace
} // namespace tdem
