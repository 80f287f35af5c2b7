// rowFromTop, the one CPU row flip: top-down images read as stored, bottom-up ones from their
// last row, in buffers that may hold more than the image.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "io/image_rows.hpp"

namespace crystals {
namespace {

// Three rows of two bytes each; every byte names its stored row (10, 20, 30).
const std::vector<uint8_t> kRows = {10, 10, 20, 20, 30, 30};

TEST(ImageRows, TopDownRowsReadAsStored) {
    for (uint32_t y = 0; y < 3; ++y) {
        const auto row = rowFromTop(kRows, 2, 3, y, false);
        ASSERT_EQ(row.size(), 2u);
        EXPECT_EQ(row.data(), kRows.data() + 2 * y);
    }
}

TEST(ImageRows, BottomUpRowsReadFromTheLast) {
    EXPECT_EQ(rowFromTop(kRows, 2, 3, 0, true)[0], 30);
    EXPECT_EQ(rowFromTop(kRows, 2, 3, 1, true)[0], 20);
    EXPECT_EQ(rowFromTop(kRows, 2, 3, 2, true)[0], 10);
    EXPECT_EQ(rowFromTop(kRows, 2, 3, 2, true).size(), 2u);
}

TEST(ImageRows, ALargerBufferKeepsItsTailOutOfTheImage) {
    // A buffer grown for a larger frame: a 2-row image in its first 4 bytes.
    EXPECT_EQ(rowFromTop(kRows, 2, 2, 0, true)[0], 20);
    EXPECT_EQ(rowFromTop(kRows, 2, 2, 1, true)[0], 10);
}

}  // namespace
}  // namespace crystals
