// Golden-image comparison. stb_image decodes (its implementation private to this file); writing
// goes through the engine's crystals::writePng (engine/io: its own encoder, png_encode).
#include "support/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "io/png.hpp"

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

namespace crystals::test {
namespace {

bool consistent(const Image& image) {
    return image.rgba.size() == size_t{image.width} * image.height * 4;
}

std::string sizeText(const Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

}  // namespace

Image loadPng(const std::filesystem::path& path) {
    int width = 0, height = 0, channels = 0;
    stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
    if (pixels == nullptr) {
        throw std::runtime_error("cannot load \"" + path.string() + "\": " + stbi_failure_reason());
    }
    Image image{static_cast<uint32_t>(width), static_cast<uint32_t>(height), {}};
    image.rgba.assign(pixels, pixels + size_t{image.width} * image.height * 4);
    stbi_image_free(pixels);
    return image;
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
    const size_t pixels = size_t{actual.width} * actual.height;
    double squares = 0.0;
    size_t differing = 0;
    int maxDiff = 0;
    for (size_t p = 0; p < pixels; ++p) {
        int pixelMax = 0;
        for (size_t c = 0; c < 4; ++c) {
            const int d = std::abs(int{actual.rgba[p * 4 + c]} - int{expected.rgba[p * 4 + c]});
            squares += double(d) * d;
            pixelMax = std::max(pixelMax, d);
        }
        maxDiff = std::max(maxDiff, pixelMax);
        if (pixelMax > t.perPixelThreshold) ++differing;
    }
    const double mse = pixels == 0 ? 0.0 : squares / double(pixels * 4);
    result.psnr = mse == 0.0 ? std::numeric_limits<double>::infinity()
                             : 10.0 * std::log10(255.0 * 255.0 / mse);
    result.maxDiff = maxDiff;
    result.differingShare = pixels == 0 ? 0.0 : double(differing) / double(pixels);
    result.passed = result.differingShare <= t.maxDifferingShare && result.psnr >= t.minPsnr;

    char text[256];
    std::snprintf(text, sizeof text,
                  "%s: PSNR %.2f dB (min %.2f), %.3f%% of pixels differ by more than %d "
                  "(max %.3f%%), largest difference %d",
                  result.passed ? "match" : "MISMATCH", result.psnr, t.minPsnr,
                  100.0 * result.differingShare, t.perPixelThreshold, 100.0 * t.maxDifferingShare,
                  maxDiff);
    result.summary = text;
    return result;
}

Image shifted(const Image& image, int levels) {
    Image out = image;
    for (size_t i = 0; i < out.rgba.size(); ++i)
        if (i % 4 != 3)
            out.rgba[i] = static_cast<uint8_t>(std::clamp(out.rgba[i] + levels, 0, 255));
    return out;
}

void writeFailureImages(const std::filesystem::path& dir, const std::string& name,
                        const Image& actual, const Image& expected) {
    std::filesystem::create_directories(dir);
    if (consistent(actual) && !actual.rgba.empty())
        writePng(dir / (name + ".actual.png"), actual.width, actual.height, actual.rgba, false);
    if (consistent(expected) && !expected.rgba.empty()) {
        writePng(dir / (name + ".expected.png"), expected.width, expected.height, expected.rgba,
                 false);
    }
    if (!consistent(actual) || !consistent(expected)) return;

    Image diff;
    diff.width = std::max(actual.width, expected.width);
    diff.height = std::max(actual.height, expected.height);
    if (diff.width == 0 || diff.height == 0) return;
    diff.rgba.resize(size_t{diff.width} * diff.height * 4);
    for (uint32_t y = 0; y < diff.height; ++y) {
        for (uint32_t x = 0; x < diff.width; ++x) {
            uint8_t* out = &diff.rgba[(size_t{y} * diff.width + x) * 4];
            const bool inActual = x < actual.width && y < actual.height;
            const bool inExpected = x < expected.width && y < expected.height;
            if (!inActual || !inExpected) {
                out[0] = 255, out[1] = 0, out[2] = 255, out[3] = 255;
                continue;
            }
            const uint8_t* a = &actual.rgba[(size_t{y} * actual.width + x) * 4];
            const uint8_t* e = &expected.rgba[(size_t{y} * expected.width + x) * 4];
            for (int c = 0; c < 3; ++c)
                out[c] = static_cast<uint8_t>(std::min(255, 4 * std::abs(int{a[c]} - int{e[c]})));
            out[3] = 255;
        }
    }
    writePng(dir / (name + ".diff.png"), diff.width, diff.height, diff.rgba, false);
}

}  // namespace crystals::test
