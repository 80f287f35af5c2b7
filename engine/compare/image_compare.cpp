#include "compare/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace crystals::compare {
namespace {

bool consistent(const Image& image) {
    return image.rgba.size() == size_t{image.width} * image.height * 4;
}

std::string sizeText(const Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

// The squared differences, the largest and the pixels over the threshold, into `result`.
void measure(const Image& actual, const Image& expected, int threshold, CompareResult& result) {
    const size_t pixels = size_t{actual.width} * actual.height;
    double squares = 0.0;
    int maxDiff = 0;
    for (size_t p = 0; p < pixels; ++p) {
        int pixelMax = 0;
        for (size_t c = 0; c < 4; ++c) {
            const int d = std::abs(int{actual.rgba[p * 4 + c]} - int{expected.rgba[p * 4 + c]});
            squares += double(d) * d;
            pixelMax = std::max(pixelMax, d);
        }
        maxDiff = std::max(maxDiff, pixelMax);
        if (pixelMax > threshold) ++result.differingPixels;
    }
    const double mse = pixels == 0 ? 0.0 : squares / double(pixels * 4);
    result.psnr = mse == 0.0 ? std::numeric_limits<double>::infinity()
                             : 10.0 * std::log10(255.0 * 255.0 / mse);
    result.maxDiff = maxDiff;
    result.differingShare = pixels == 0 ? 0.0 : double(result.differingPixels) / double(pixels);
}

}  // namespace

std::string toleranceText(const Tolerance& t) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "PSNR >= %g dB and at most %g%% of pixels with a channel differing by more "
                  "than %d",
                  t.minPsnr, 100.0 * t.maxDifferingShare, t.perPixelThreshold);
    return text;
}

CompareResult compareImages(const Image& actual, const Image& expected, const Tolerance& t) {
    CompareResult result;
    if (!consistent(actual) || !consistent(expected)) {
        result.summary = "an image's pixel data does not match its size";
        return result;
    }
    if (actual.width != expected.width || actual.height != expected.height) {
        result.summary =
            "size " + sizeText(actual) + " differs from the expected " + sizeText(expected);
        return result;
    }
    result.comparable = true;
    measure(actual, expected, t.perPixelThreshold, result);
    result.passed = result.differingShare <= t.maxDifferingShare && result.psnr >= t.minPsnr;

    char text[256];
    std::snprintf(text, sizeof text,
                  "%s: PSNR %.2f dB (min %.2f), %.3f%% of pixels differ by more than %d "
                  "(max %.3f%%), largest difference %d",
                  result.passed ? "match" : "MISMATCH", result.psnr, t.minPsnr,
                  100.0 * result.differingShare, t.perPixelThreshold, 100.0 * t.maxDifferingShare,
                  int(result.maxDiff));
    result.summary = text;
    return result;
}

}  // namespace crystals::compare
