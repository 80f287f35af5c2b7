// Helpers of the user-effect tests: run crystals headless on lavapipe, compare images, each
// test in a temporary folder of its own (kept when it fails, with the failure images).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/expect_contains.hpp"
#include "support/image_compare.hpp"
#include "support/temp_dir.hpp"

namespace crystals::test {

std::string effect(const std::string& file);  // EFFECTS_DIR/file

struct RunResult {
    int status = -1;
    std::string log;
};
// crystals --headless --validate --gpu llvmpipe --size 160x90 --out DIR/NAME.png ARGS..., in DIR.
RunResult runCrystals(const std::filesystem::path& dir, const std::string& name,
                      const std::vector<std::string>& args);
// The same, expecting exit 0; returns the image.
Image render(const std::filesystem::path& dir, const std::string& name,
             const std::vector<std::string>& args);

// Pixel accessors; (x, y) with y counted from the PNG's top row.
inline const uint8_t* pixel(const Image& image, uint32_t x, uint32_t y) {
    return &image.rgba[(size_t(y) * image.width + x) * 4];
}
// Applies f(r, g, b, x, yFromBottom) -> (r, g, b) in 0..1 to every pixel, rounding to 8 bits.
template <class F>
Image mapPixels(const Image& in, F f) {
    Image out = in;
    for (uint32_t y = 0; y < in.height; ++y)
        for (uint32_t x = 0; x < in.width; ++x) {
            const uint8_t* p = pixel(in, x, y);
            double rgb[3] = {p[0] / 255.0, p[1] / 255.0, p[2] / 255.0};
            f(rgb, x, in.height - 1 - y);
            uint8_t* q = &out.rgba[(size_t(y) * in.width + x) * 4];
            for (int c = 0; c < 3; ++c) {
                const double v = rgb[c] < 0 ? 0 : rgb[c] > 1 ? 1 : rgb[c];
                q[c] = static_cast<uint8_t>(v * 255.0 + 0.5);
            }
            q[3] = 255;
        }
    return out;
}

// A test with its own folder: what it runs writes there, and failure images go there too.
class EffectsTest : public testing::Test {
  protected:
    const std::filesystem::path& workDir() const { return dir_.path(); }
    RunResult runCrystals(const std::string& name, const std::vector<std::string>& args) const {
        return crystals::test::runCrystals(workDir(), name, args);
    }
    Image render(const std::string& name, const std::vector<std::string>& args) const {
        return crystals::test::render(workDir(), name, args);
    }
    // EXPECTs the two images match within `t`, writing the failure images when they do not.
    void expectMatch(const Image& actual, const Image& expected, const std::string& name,
                     const Tolerance& t = kGoldenTolerance) const;

  private:
    TempDir dir_;
};

// What the tests of a running program share: an effect file saved as editors save (a temporary
// file renamed over it), and the frames the run has written so far.
void saveAtomically(const std::filesystem::path& path, const std::string& text);
// The highest frame of DIR/f%06d.png written so far; -1 before any.
int lastFrame(const std::filesystem::path& dir);

}  // namespace crystals::test
