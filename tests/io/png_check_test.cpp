// The check --skip-existing makes of a frame already on disk (io/png_check): a frame as the
// encoder writes it passes; every truncation and every flipped byte fails, as do another size,
// another format and pixel data that are not a zlib stream. Where libspng's full decode refuses
// such a file, the check refuses it too.
#include <gtest/gtest.h>

#include <libdeflate.h>

#include <cstring>
#include <string>
#include <vector>

#include "io/image_decode.hpp"
#include "io/png_check.hpp"
#include "io/png_encode.hpp"

namespace crystals {
namespace {

std::vector<uint8_t> pixels(uint32_t width, uint32_t height, uint8_t alpha) {
    std::vector<uint8_t> rgba(size_t{width} * height * 4);
    for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = uint8_t(i % 4 == 3 ? alpha : i * 37 % 251);
    return rgba;
}

std::vector<uint8_t> frame(uint32_t width, uint32_t height, uint8_t alpha = 255) {
    return encodePng(width, height, pixels(width, height, alpha), true);
}

std::optional<std::string> problem(const std::vector<uint8_t>& png, uint32_t width,
                                   uint32_t height) {
    return framePngProblem(std::as_bytes(std::span(png)), width, height);
}

bool decodes(const std::vector<uint8_t>& png) {
    try {
        decodeImage(std::as_bytes(std::span(png)), "frame");
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

// The chunk of `type`'s data offset (its first chunk).
size_t chunkData(const std::vector<uint8_t>& png, const char* type) {
    for (size_t at = 8; at + 12 <= png.size();) {
        const uint32_t length =
            uint32_t(png[at]) << 24 | png[at + 1] << 16 | png[at + 2] << 8 | png[at + 3];
        if (std::memcmp(&png[at + 4], type, 4) == 0) return at + 8;
        at += 12 + length;
    }
    ADD_FAILURE() << "no chunk " << type;
    return 0;
}

// After a change to a chunk's data: its CRC made to match again.
void fixCrc(std::vector<uint8_t>& png, const char* type) {
    const size_t data = chunkData(png, type);
    const uint32_t length =
        uint32_t(png[data - 8]) << 24 | png[data - 7] << 16 | png[data - 6] << 8 | png[data - 5];
    const uint32_t crc = libdeflate_crc32(0, &png[data - 4], 4 + size_t{length});
    for (int i = 0; i < 4; ++i) png[data + length + i] = uint8_t(crc >> (24 - 8 * i));
}

TEST(PngCheck, FramesAsTheEncoderWritesThemPass) {
    EXPECT_EQ(problem(frame(160, 90), 160, 90), std::nullopt);   // opaque: RGB
    EXPECT_EQ(problem(frame(33, 7, 128), 33, 7), std::nullopt);  // translucent: RGBA
    EXPECT_EQ(problem(frame(1, 1), 1, 1), std::nullopt);
}

TEST(PngCheck, EveryTruncationFails) {
    const std::vector<uint8_t> png = frame(40, 20);
    for (size_t size = 0; size < png.size(); ++size) {
        const std::vector<uint8_t> cut(png.begin(), png.begin() + long(size));
        const auto why = problem(cut, 40, 20);
        ASSERT_TRUE(why) << "cut at " << size << " of " << png.size() << " passed";
        // libspng refuses every cut into the pixel data too; it stops at the zlib stream's end,
        // so a file cut in the IDAT's CRC or without IEND still decodes there.
        if (size + 16 < png.size()) {
            EXPECT_FALSE(decodes(cut)) << size;
        }
    }
    const std::vector<uint8_t> cut(png.begin(), png.end() - 12);  // IEND gone
    EXPECT_EQ(problem(cut, 40, 20), "truncated: no IEND chunk");
    EXPECT_EQ(problem({}, 40, 20), "empty");
}

TEST(PngCheck, EveryFlippedByteFails) {
    const std::vector<uint8_t> png = frame(40, 20);
    for (size_t at = 0; at < png.size(); ++at) {
        std::vector<uint8_t> bad = png;
        bad[at] ^= 0x10;
        EXPECT_TRUE(problem(bad, 40, 20)) << "a flip at byte " << at << " passed";
    }
    std::vector<uint8_t> bad = png;
    bad[chunkData(png, "IDAT") + 50] ^= 1;
    EXPECT_EQ(problem(bad, 40, 20), "chunk IDAT is corrupt (its CRC-32 does not match)");
}

TEST(PngCheck, AnotherSizeOrFormatFails) {
    EXPECT_EQ(problem(frame(64, 36), 160, 90), "64x36, not 160x90");
    std::vector<uint8_t> deep = frame(40, 20);
    deep[chunkData(deep, "IHDR") + 8] = 16;  // bit depth
    fixCrc(deep, "IHDR");
    EXPECT_EQ(problem(deep, 40, 20),
              "bit depth 16, colour type 2: not the 8-bit RGB or RGBA, not interlaced, that "
              "crystals writes");
    std::vector<uint8_t> after = frame(40, 20);
    after.push_back(0);
    EXPECT_EQ(problem(after, 40, 20), "1 bytes after IEND");
}

// Pixel data that do not start as a zlib stream, their CRC made to match.
TEST(PngCheck, PixelDataWithoutAZlibHeaderFail) {
    for (const uint8_t first : {0x00, 0x79, 0x88}) {  // no header; CM 9; CINFO 8
        std::vector<uint8_t> bad = frame(40, 20);
        bad[chunkData(bad, "IDAT")] = first;
        fixCrc(bad, "IDAT");
        EXPECT_EQ(problem(bad, 40, 20), "the pixel data do not start with a zlib header")
            << int(first);
        EXPECT_FALSE(decodes(bad)) << int(first);
    }
}

}  // namespace
}  // namespace crystals
