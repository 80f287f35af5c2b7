// The golden-image comparison itself: identical images pass, small noise passes, a different
// region, a different size or a uniform shift of three levels fails, and the failure images
// are written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "support/image_compare.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace crystals::test {
namespace {

// A smooth gradient, the kind of picture a render produces.
Image gradient(uint32_t w, uint32_t h) {
    Image image{w, h, std::vector<uint8_t>(size_t{w} * h * 4)};
    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            uint8_t* p = &image.rgba[(size_t{y} * w + x) * 4];
            p[0] = static_cast<uint8_t>(x * 255 / (w - 1));
            p[1] = static_cast<uint8_t>(y * 255 / (h - 1));
            p[2] = static_cast<uint8_t>((x + y) % 256);
            p[3] = 255;
        }
    }
    return image;
}

TEST(ImageCompare, IdenticalPasses) {
    const Image a = gradient(64, 48);
    const CompareResult r = compareImages(a, a, kGoldenTolerance);
    EXPECT_TRUE(r.passed) << r.summary;
    EXPECT_TRUE(std::isinf(r.psnr));
    EXPECT_EQ(r.maxDiff, 0.0);
    EXPECT_EQ(r.differingShare, 0.0);
}

TEST(ImageCompare, TinyNoisePasses) {
    const Image expected = gradient(64, 48);
    Image actual = expected;
    uint32_t seed = 12345;
    for (size_t i = 0; i < actual.rgba.size(); i += 4) {
        seed = seed * 1664525u + 1013904223u;
        const int delta = static_cast<int>((seed >> 24) % 7) - 3;  // -3..3
        actual.rgba[i] = static_cast<uint8_t>(std::clamp(actual.rgba[i] + delta, 0, 255));
    }
    const CompareResult r = compareImages(actual, expected, kGoldenTolerance);
    EXPECT_TRUE(r.passed) << r.summary;
    EXPECT_LE(r.maxDiff, 3.0);
    EXPECT_GT(r.psnr, 40.0);
    EXPECT_EQ(r.differingShare, 0.0);
}

TEST(ImageCompare, DifferentRegionFails) {
    const Image expected = gradient(64, 48);
    Image actual = expected;
    for (uint32_t y = 10; y < 20; ++y)  // a 10x10 block, 3.3% of the picture, inverted
        for (uint32_t x = 10; x < 20; ++x)
            for (int c = 0; c < 3; ++c) {
                uint8_t& v = actual.rgba[(size_t{y} * 64 + x) * 4 + c];
                v = static_cast<uint8_t>(255 - v);
            }
    const CompareResult r = compareImages(actual, expected, kGoldenTolerance);
    EXPECT_FALSE(r.passed) << r.summary;
    EXPECT_GT(r.differingShare, 0.02);
    EXPECT_GT(r.maxDiff, 100.0);
    EXPECT_NE(r.summary.find("MISMATCH"), std::string::npos) << r.summary;
}

TEST(ImageCompare, OneBadPixelWithinShareStillChecksPsnr) {
    const Image expected = gradient(100, 100);
    Image actual = expected;
    actual.rgba[0] = static_cast<uint8_t>(255 - actual.rgba[0]);
    const CompareResult loose = compareImages(actual, expected, kGoldenTolerance);
    EXPECT_TRUE(loose.passed) << loose.summary;  // 0.01% of the pixels, high PSNR
    EXPECT_DOUBLE_EQ(loose.differingShare, 1e-4);
    Tolerance strict = kGoldenTolerance;
    strict.maxDifferingShare = 0.0;
    EXPECT_FALSE(compareImages(actual, expected, strict).passed);
}

// Three levels brighter or darker in R, G and B fails, on a smooth picture and on every golden
// (real lavapipe renders). That today's renders pass is Golden.MatchesUnderValidation's part,
// on the device: it also checks that each render shifted by three levels fails.
TEST(ImageCompare, UniformShiftOfThreeLevelsFails) {
    const Image smooth = gradient(64, 48);
    for (int levels : {3, -3}) {
        const CompareResult r = compareImages(shifted(smooth, levels), smooth, kGoldenTolerance);
        EXPECT_FALSE(r.passed) << levels << ": " << r.summary;
        EXPECT_EQ(r.maxDiff, 3.0);
    }
    size_t goldens = 0;
    for (const auto& entry : fs::directory_iterator(CRYSTALS_GOLDEN_DIR)) {
        if (entry.path().extension() != ".png") continue;
        ++goldens;
        const Image golden = loadPng(entry.path());
        for (int levels : {3, -3}) {
            const CompareResult r =
                compareImages(shifted(golden, levels), golden, kGoldenTolerance);
            EXPECT_FALSE(r.passed) << entry.path().filename() << " " << levels << ": " << r.summary;
        }
    }
    EXPECT_GT(goldens, 0u);
}

// One level everywhere, the size of the rounding between the GPU and the CPU references, passes.
TEST(ImageCompare, UniformShiftOfOneLevelPasses) {
    const Image smooth = gradient(64, 48);
    EXPECT_TRUE(compareImages(shifted(smooth, 1), smooth, kGoldenTolerance).passed);
}

TEST(ImageCompare, SizeMismatchFails) {
    const CompareResult r = compareImages(gradient(64, 48), gradient(48, 64), kGoldenTolerance);
    EXPECT_FALSE(r.passed);
    EXPECT_NE(r.summary.find("64x48"), std::string::npos) << r.summary;
    EXPECT_NE(r.summary.find("48x64"), std::string::npos) << r.summary;
}

TEST(ImageCompare, WritesFailureImagesAndLoadsThem) {
    const TempDir temp;
    const fs::path dir = temp / "nested";
    const Image expected = gradient(32, 16);
    Image actual = expected;
    actual.rgba[4 * 5] = static_cast<uint8_t>(actual.rgba[4 * 5] ^ 0x40);
    writeFailureImages(dir, "scene", actual, expected);
    const Image a = loadPng(dir / "scene.actual.png");
    const Image e = loadPng(dir / "scene.expected.png");
    const Image d = loadPng(dir / "scene.diff.png");
    EXPECT_EQ(a.rgba, actual.rgba);
    EXPECT_EQ(e.rgba, expected.rgba);
    ASSERT_EQ(d.width, 32u);
    ASSERT_EQ(d.height, 16u);
    EXPECT_EQ(d.rgba[4 * 5], 255);  // 64 * 4 saturates: amplified
    EXPECT_EQ(d.rgba[0], 0);        // identical pixel: black
    EXPECT_EQ(d.rgba[3], 255);
}

TEST(ImageCompare, LoadMissingThrowsNamingThePath) {
    try {
        loadPng("/nonexistent/golden.png");
        FAIL() << "no exception";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/golden.png"), std::string::npos);
    }
}

}  // namespace
}  // namespace crystals::test
