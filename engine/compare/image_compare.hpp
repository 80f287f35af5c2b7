// The one image comparison of crystals: `crystals --compare`, `--self-check` and the golden
// tests (tests/support/image_compare) all judge two pictures with this code and its tolerance.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace crystals::compare {

struct Image {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;  // width * height * 4, rows top to bottom
};

// The defaults are the golden tolerance, for any render compared with the expected picture of
// the same frame (a golden, the headless render of a window's frame, a CPU reference). A pair
// matches when its PSNR (over R, G, B and A) is at least minPsnr and at most maxDifferingShare
// of its pixels have a channel that differs by more than perPixelThreshold.
// Measured on lavapipe (Mesa 22.3.6): renders against their goldens differ by at most 5 levels
// with PSNR >= 48.9 dB; window against headless and GPU effects against their CPU references
// by at most 1 level; 128-bit vectors against 256-bit ones by 1 level (docs/compare.md). A
// uniform shift of 3 levels in R, G and B is 39.8 dB, of 2 levels 43.3 dB: both fail. MSAA
// against none is 37.8 dB with 1.4% of pixels over 8: it fails too.
struct Tolerance {
    int perPixelThreshold = 8;         // max channel abs diff for a pixel to count as differing
    double maxDifferingShare = 0.001;  // share of differing pixels allowed, 0..1
    double minPsnr = 45.0;             // dB, over all four channels
};
inline constexpr Tolerance kGoldenTolerance{};

struct CompareResult {
    bool passed = false;
    bool comparable = false;      // same size: the figures below are measured
    double psnr = 0.0;            // infinity for identical images
    double maxDiff = 0.0;         // largest channel abs diff, 0..255
    double differingShare = 0.0;  // share of pixels over the threshold, 0..1
    uint64_t differingPixels = 0;
    std::string summary;  // one line: the figures and the verdict, or why they differ
};

// Images of different sizes never pass (the summary names both sizes).
CompareResult compareImages(const Image& actual, const Image& expected, const Tolerance& t);

// "PSNR >= 45 dB and at most 0.1% of pixels with a channel differing by more than 8".
std::string toleranceText(const Tolerance& t);

}  // namespace crystals::compare
