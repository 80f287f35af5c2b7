// The command line's values read from text: each accepted form, and the texts refused.
#include <gtest/gtest.h>

#include <string_view>
#include <vector>

#include "cli/text_values.hpp"

namespace crystals {
namespace {

using Parts = std::vector<std::string_view>;

TEST(TextValues, TrimRemovesOuterSpacesOnly) {
    EXPECT_EQ(trim("  a b  "), "a b");
    EXPECT_EQ(trim("a"), "a");
    EXPECT_EQ(trim("   "), "");
    EXPECT_EQ(trim(""), "");
    EXPECT_EQ(trim("\ta\t"), "\ta\t");  // spaces only
}

TEST(TextValues, SplitKeepsEmptyParts) {
    EXPECT_EQ(split("a,b,c", ','), (Parts{"a", "b", "c"}));
    EXPECT_EQ(split("a,,b", ','), (Parts{"a", "", "b"}));
    EXPECT_EQ(split(",a,", ','), (Parts{"", "a", ""}));
    EXPECT_EQ(split("", ','), (Parts{""}));
    EXPECT_EQ(split("a b", ','), (Parts{"a b"}));
    EXPECT_EQ(split("1x2", 'x'), (Parts{"1", "2"}));
}

TEST(TextValues, UnsignedIsDigitsWithinBounds) {
    EXPECT_EQ(toUnsigned("0", 0, 10), 0u);
    EXPECT_EQ(toUnsigned("10", 0, 10), 10u);
    EXPECT_EQ(toUnsigned("007", 0, 10), 7u);
    EXPECT_EQ(toUnsigned("1234567890123456789", 0, UINT64_MAX), 1234567890123456789u);
    EXPECT_EQ(toUnsigned("11", 0, 10), std::nullopt);
    EXPECT_EQ(toUnsigned("2", 3, 10), std::nullopt);
    for (const char* bad :
         {"", "-1", "+1", " 1", "1 ", "1a", "1.0", "0x10", "12345678901234567890" /* 20 digits */})
        EXPECT_EQ(toUnsigned(bad, 0, UINT64_MAX), std::nullopt) << bad;
}

TEST(TextValues, FloatIsFiniteWithSpacesAndPlus) {
    EXPECT_EQ(toFloat("1.5"), 1.5f);
    EXPECT_EQ(toFloat(" +1.5 "), 1.5f);
    EXPECT_EQ(toFloat("-2"), -2.0f);
    EXPECT_EQ(toFloat("1e-3"), 1e-3f);
    EXPECT_EQ(toFloat(".25"), 0.25f);
    for (const char* bad : {"", " ", "+", "++1", "1.5x", "1,5", "nan", "inf", "-inf", "1e39", "x"})
        EXPECT_EQ(toFloat(bad), std::nullopt) << bad;
}

TEST(TextValues, Vec3IsThreeFloats) {
    EXPECT_EQ(toVec3("1,2,3"), glm::vec3(1, 2, 3));
    EXPECT_EQ(toVec3(" -1.5, +2 ,0 "), glm::vec3(-1.5f, 2, 0));
    for (const char* bad : {"", "1,2", "1,2,3,4", "1,,3", "1,2,x", "1;2;3"})
        EXPECT_EQ(toVec3(bad), std::nullopt) << bad;
}

TEST(TextValues, PairIsTwoIntegersWithinBounds) {
    int a = 0, b = 0;
    EXPECT_TRUE(toPair("640x360", 'x', 1, 65536, a, b));
    EXPECT_EQ(a, 640);
    EXPECT_EQ(b, 360);
    EXPECT_TRUE(toPair("-5:7", ':', -10, 10, a, b));
    EXPECT_EQ(a, -5);
    EXPECT_EQ(b, 7);
    EXPECT_TRUE(toPair("-10:10", ':', -10, 10, a, b));
    EXPECT_EQ(a, -10);
    EXPECT_EQ(b, 10);
    for (const char* bad : {"0x5", "5x0", "5", "x5", "5x", "5x-", "--5x1", "+5x1", "5x3x2", " 5x3",
                            "11x1", "1048577x1"})
        EXPECT_FALSE(toPair(bad, 'x', 1, 10, a, b)) << bad;
    EXPECT_FALSE(toPair("-11:0", ':', -10, 10, a, b));
}

}  // namespace
}  // namespace crystals
