// The heat map: agreeing pixels as the expected picture's dimmed grey, differing ones coloured
// by size against the threshold, magenta beyond one picture.
#include <gtest/gtest.h>

#include "compare/heat_map.hpp"

namespace crystals::compare {
namespace {

Image flat(uint32_t w, uint32_t h, uint8_t r, uint8_t g, uint8_t b) {
    Image image{w, h, std::vector<uint8_t>(size_t{w} * h * 4)};
    for (size_t i = 0; i < image.rgba.size(); i += 4)
        image.rgba[i] = r, image.rgba[i + 1] = g, image.rgba[i + 2] = b, image.rgba[i + 3] = 255;
    return image;
}

std::array<uint8_t, 3> at(const Image& image, uint32_t x, uint32_t y) {
    const uint8_t* p = &image.rgba[(size_t{y} * image.width + x) * 4];
    return {p[0], p[1], p[2]};
}

TEST(HeatMap, ColoursWithinAndBeyondTheThreshold) {
    const auto small = heatColour(1, 8), edge = heatColour(8, 8);
    EXPECT_EQ(small[0], 0);  // blue family within the tolerance's threshold
    EXPECT_EQ(edge[0], 0);
    EXPECT_GT(edge[1], small[1]);  // brighter towards the threshold
    const auto over = heatColour(9, 8), far = heatColour(200, 8);
    EXPECT_EQ(over[0], 255);  // yellow to red beyond it
    EXPECT_GT(over[1], 200);
    EXPECT_EQ(far, (std::array<uint8_t, 3>{255, 0, 0}));
    EXPECT_EQ(heatColour(0 + 1, 0)[0], 255);  // threshold 0: every difference is beyond it
}

TEST(HeatMap, DimsAgreementAndColoursDifferences) {
    const Image expected = flat(4, 2, 240, 240, 240);
    Image actual = expected;
    actual.rgba[(1 * 4 + 2) * 4 + 1] = 100;  // pixel (2, 1): green 140 levels lower
    actual.rgba[(0 * 4 + 1) * 4 + 0] = 238;  // pixel (1, 0): red 2 levels lower
    const Image heat = heatMap(actual, expected, 8);
    ASSERT_EQ(heat.width, 4u);
    ASSERT_EQ(heat.height, 2u);
    EXPECT_EQ(at(heat, 0, 0), (std::array<uint8_t, 3>{80, 80, 80}));  // a third of 240
    EXPECT_EQ(at(heat, 2, 1), heatColour(140, 8));
    EXPECT_EQ(at(heat, 1, 0), heatColour(2, 8));
    for (size_t i = 3; i < heat.rgba.size(); i += 4) EXPECT_EQ(heat.rgba[i], 255);
}

TEST(HeatMap, MagentaWhereOnlyOnePictureHasPixels) {
    const Image heat = heatMap(flat(2, 2, 0, 0, 0), flat(3, 1, 0, 0, 0), 8);
    ASSERT_EQ(heat.width, 3u);
    ASSERT_EQ(heat.height, 2u);
    EXPECT_EQ(at(heat, 0, 0), (std::array<uint8_t, 3>{0, 0, 0}));
    EXPECT_EQ(at(heat, 2, 0), (std::array<uint8_t, 3>{255, 0, 255}));
    EXPECT_EQ(at(heat, 0, 1), (std::array<uint8_t, 3>{255, 0, 255}));
}

}  // namespace
}  // namespace crystals::compare
