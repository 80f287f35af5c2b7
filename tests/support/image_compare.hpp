// Image comparison for golden-image tests: load PNGs, compare with tolerances (per-pixel
// threshold, share of differing pixels, PSNR), and write actual/expected/diff on failure.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace crystals::test {

struct Image {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;  // width * height * 4, rows top to bottom
};

// Any PNG, converted to RGBA8. Throws std::runtime_error naming the path.
Image loadPng(const std::filesystem::path& path);

struct Tolerance {
    int perPixelThreshold = 24;        // max channel abs diff for a pixel to count as differing
    double maxDifferingShare = 0.005;  // share of differing pixels allowed, 0..1
    double minPsnr = 30.0;             // dB, over all four channels
};

struct CompareResult {
    bool passed = false;
    double psnr = 0.0;            // infinity for identical images
    double maxDiff = 0.0;         // largest channel abs diff, 0..255
    double differingShare = 0.0;  // share of pixels over the threshold, 0..1
    std::string summary;          // one line, for the test's failure message
};

// Images of different sizes never pass.
CompareResult compareImages(const Image& actual, const Image& expected, const Tolerance& t);

// Writes dir/name.actual.png, dir/name.expected.png and dir/name.diff.png (channel differences
// amplified 4x; magenta where only one image has pixels). Creates `dir` if needed.
void writeFailureImages(const std::filesystem::path& dir, const std::string& name,
                        const Image& actual, const Image& expected);

}  // namespace crystals::test
