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

// The defaults are the golden tolerance: for any render compared with the expected picture of
// the same frame (a golden, the headless render of a window's frame, a CPU reference).
// Measured on lavapipe (Mesa 22.3.6): renders against their goldens differ by at most 5 levels
// with PSNR >= 48.9 dB (the goldens predate the sky LOD of 6bc1cce); window against headless
// and GPU effects against their CPU references by at most 1 level. A uniform shift of 3 levels
// in R, G and B is 39.8 dB, of 2 levels 43.3 dB: both fail. MSAA against none is 37.8 dB with
// 1.4% of pixels over 8: it fails too.
struct Tolerance {
    int perPixelThreshold = 8;         // max channel abs diff for a pixel to count as differing
    double maxDifferingShare = 0.001;  // share of differing pixels allowed, 0..1
    double minPsnr = 45.0;             // dB, over all four channels
};
inline constexpr Tolerance kGoldenTolerance{};

struct CompareResult {
    bool passed = false;
    double psnr = 0.0;            // infinity for identical images
    double maxDiff = 0.0;         // largest channel abs diff, 0..255
    double differingShare = 0.0;  // share of pixels over the threshold, 0..1
    std::string summary;          // one line, for the test's failure message
};

// Images of different sizes never pass.
CompareResult compareImages(const Image& actual, const Image& expected, const Tolerance& t);

// `image` with `levels` added to R, G and B (clamped to 0..255), alpha unchanged.
Image shifted(const Image& image, int levels);

// Writes dir/name.actual.png, dir/name.expected.png and dir/name.diff.png (channel differences
// amplified 4x; magenta where only one image has pixels). Creates `dir` if needed.
void writeFailureImages(const std::filesystem::path& dir, const std::string& name,
                        const Image& actual, const Image& expected);

}  // namespace crystals::test
