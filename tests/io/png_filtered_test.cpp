// The PNG encoder in two halves (filterPngRows on one thread, encodeFilteredPng on another, as
// a sequence runs them): the same file, byte for byte, as encodePng in one call, for opaque
// pictures (stored as RGB) and translucent ones, of odd and even widths, either row order.
#include <gtest/gtest.h>

#include <random>

#include "core/error.hpp"
#include "io/png_encode.hpp"

namespace crystals {
namespace {

std::vector<uint8_t> picture(uint32_t width, uint32_t height, bool opaque, unsigned seed) {
    std::mt19937 random(seed);
    std::vector<uint8_t> rgba(size_t{width} * height * 4);
    for (size_t i = 0; i < rgba.size(); ++i) {
        const size_t pixel = i / 4;
        // A smooth gradient with some noise, like a frame: small differences, some rare ones.
        rgba[i] = uint8_t(pixel % width + pixel / width * 3 + random() % 5);
        if (opaque && i % 4 == 3) rgba[i] = 255;
    }
    return rgba;
}

TEST(PngFiltered, TwoHalvesMakeTheSameFileAsOneCall) {
    for (const auto& [width, height] : {std::pair{1u, 1u}, {7u, 5u}, {640u, 360u}, {1281u, 9u}})
        for (bool opaque : {true, false})
            for (bool bottomUp : {false, true}) {
                const std::vector<uint8_t> rgba = picture(width, height, opaque, width + height);
                std::vector<uint8_t> filtered, png;
                filterPngRows(width, height, rgba, bottomUp, filtered);
                EXPECT_EQ(filtered.size(), (1 + size_t{width} * (opaque ? 3 : 4)) * height);
                encodeFilteredPng(width, height, filtered, png);
                EXPECT_EQ(png, encodePng(width, height, rgba, bottomUp))
                    << width << "x" << height << (opaque ? " opaque" : " translucent")
                    << (bottomUp ? " bottom-up" : "");
            }
}

TEST(PngFiltered, RowsOfTheWrongSizeThrow) {
    std::vector<uint8_t> png;
    EXPECT_THROW(encodeFilteredPng(4, 4, std::vector<uint8_t>(10), png), Error);
    EXPECT_THROW(filterPngRows(4, 4, std::vector<uint8_t>(10), false, png), Error);
}

}  // namespace
}  // namespace crystals
