// The encoder's frames as other programs read them: a frame-sized picture (several deflate
// blocks, each with a code from sampled counts) decoded by stb_image, libpng and ffmpeg, and
// the same bytes whenever and on whichever thread it is encoded.
#include <gtest/gtest.h>
#include <png.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "io/png.hpp"
#include "io/png_encode.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

namespace fs = std::filesystem;

namespace crystals {
namespace {

constexpr uint32_t kWidth = 1280, kHeight = 720;

// Smooth gradients (the sky), noise (the crystals' edges) and, in a few rows, byte values
// that nothing else has: rows that the sampled counts skip must still be coded.
std::vector<uint8_t> framelike(uint32_t seed, uint8_t alpha) {
    std::mt19937 random(seed);
    std::vector<uint8_t> rgba(size_t{kWidth} * kHeight * 4);
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            uint8_t* p = &rgba[(size_t{y} * kWidth + x) * 4];
            const bool noisy = x > 500 && x < 800 && y > 200 && y < 500;
            p[0] = uint8_t(x / 5 + (noisy ? random() % 64 : 0));
            p[1] = uint8_t(y / 3 + (noisy ? random() % 16 : 0));
            p[2] = uint8_t((x + y) / 8);
            p[3] = alpha;
            if (y % 97 == 41 && x % 13 == 0) p[0] = p[1] = uint8_t(random());
        }
    return rgba;
}

std::vector<uint8_t> withStb(const fs::path& path) {
    int w = 0, h = 0, channels = 0;
    stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (data == nullptr || uint32_t(w) != kWidth || uint32_t(h) != kHeight) return {};
    std::vector<uint8_t> pixels(data, data + size_t(w) * size_t(h) * 4);
    stbi_image_free(data);
    return pixels;
}

std::vector<uint8_t> withLibpng(const fs::path& path) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, path.c_str())) return {};
    image.format = PNG_FORMAT_RGBA;
    std::vector<uint8_t> pixels(PNG_IMAGE_SIZE(image));
    const bool read = png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr);
    if (!read || image.warning_or_error != 0 || image.width != kWidth) return {};
    return pixels;
}

std::vector<uint8_t> withFfmpeg(const fs::path& path) {
    const test::Captured c = test::capture(
        {"ffmpeg", "-v", "error", "-i", path.string(), "-f", "rawvideo", "-pix_fmt", "rgba", "-"});
    EXPECT_EQ(c.status, 0) << c.err;
    EXPECT_EQ(c.err, "");
    return {c.out.begin(), c.out.end()};
}

TEST(PngReaders, AFrameSizedPictureReadsBackTheSameInEveryReader) {
    const test::TempDir dir;
    for (const uint8_t alpha : {uint8_t{255}, uint8_t{128}}) {  // stored as RGB, then RGBA
        const std::vector<uint8_t> rgba = framelike(3, alpha);
        const fs::path path = dir.path() / ("frame-" + std::to_string(alpha) + ".png");
        writePng(path, kWidth, kHeight, rgba, false);
        EXPECT_TRUE(withStb(path) == rgba) << path << ": stb_image";
        EXPECT_TRUE(withLibpng(path) == rgba) << path << ": libpng";
        EXPECT_TRUE(withFfmpeg(path) == rgba) << path << ": ffmpeg";
    }
}

// The encoder keeps memory between calls on a thread: nothing of one picture may reach the
// next one's bytes, on that thread or another.
TEST(PngReaders, TheSamePictureIsTheSameBytesAfterAnyOtherAndOnAnyThread) {
    const std::vector<uint8_t> a = framelike(5, 255), b = framelike(9, 255);
    const std::vector<uint8_t> first = encodePng(kWidth, kHeight, a, true);
    encodePng(kWidth, kHeight, b, false);
    encodePng(64, 32, std::vector<uint8_t>(64 * 32 * 4, 7), false);
    EXPECT_TRUE(encodePng(kWidth, kHeight, a, true) == first);
    std::vector<uint8_t> elsewhere;
    std::thread([&] { elsewhere = encodePng(kWidth, kHeight, a, true); }).join();
    EXPECT_TRUE(elsewhere == first);
}

}  // namespace
}  // namespace crystals
