// The built-in effects against their definition: each is applied on the CPU to the
// unprocessed render of the same frame, and the GPU's result must match it within the golden
// tolerance (they differ by rounding: at most 1 level). This checks the effects' maths and the
// chain's ordering, independently of the goldens.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "headless_run.hpp"
#include "support/image_compare.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using crystals::test::Image;

namespace {

Image render(const fs::path& dir, const std::string& name, const std::vector<std::string>& args) {
    const auto run = crystals::test::runHeadless(dir, name, "160x90", args);
    EXPECT_EQ(run.status, 0) << run.log;
    return crystals::test::loadPng(run.out);
}

Image invert(const Image& in) {
    Image out = in;
    for (size_t i = 0; i < out.rgba.size(); i += 4)
        for (size_t c = 0; c < 3; ++c) out.rgba[i + c] = 255 - in.rgba[i + c];
    return out;
}

// The definition: 3x3 Gaussian at one-pixel spacing (edges clamped), mixed toward the sharp
// pixel by clamp(0.7 - distance from the centre in texture units, 0, 1).
Image blur(const Image& in) {
    Image out = in;
    const int w = static_cast<int>(in.width), h = static_cast<int>(in.height);
    auto at = [&](int x, int y, int c) {
        x = std::clamp(x, 0, w - 1);
        y = std::clamp(y, 0, h - 1);
        return double(in.rgba[(size_t(y) * w + x) * 4 + c]);
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double u = (x + 0.5) / w - 0.5, v = (y + 0.5) / h - 0.5;
            const double sharpness = std::clamp(0.7 - std::sqrt(u * u + v * v), 0.0, 1.0);
            for (int c = 0; c < 3; ++c) {
                double sum = 0;
                for (int j = -1; j <= 1; ++j)
                    for (int i = -1; i <= 1; ++i)
                        sum += (2 - std::abs(i)) * (2 - std::abs(j)) * at(x + i, y + j, c);
                const double value = sum / 16.0 * (1 - sharpness) + at(x, y, c) * sharpness;
                out.rgba[(size_t(y) * w + x) * 4 + c] = static_cast<uint8_t>(std::lround(value));
            }
        }
    return out;
}

// The unprocessed render is made once, in a folder of the suite's; every test renders into
// its own.
class BuiltinEffects : public testing::Test {
  protected:
    static void SetUpTestSuite() {
        suiteDir_ = new crystals::test::TempDir;
        plain_ = new Image(::render(suiteDir_->path(), "none", {"--effects", "none"}));
    }
    static void TearDownTestSuite() {
        delete plain_;
        delete suiteDir_;
    }
    static const Image& plain() { return *plain_; }
    Image render(const std::string& name, const std::vector<std::string>& args) const {
        return ::render(dir_.path(), name, args);
    }
    void expectMatch(const Image& actual, const Image& expected, const std::string& name) const {
        auto r = crystals::test::compareImages(actual, expected, crystals::test::kGoldenTolerance);
        if (!r.passed) crystals::test::writeFailureImages(dir_.path(), name, actual, expected);
        EXPECT_TRUE(r.passed) << name << ": " << r.summary;
    }

    crystals::test::TempDir dir_;
    static crystals::test::TempDir* suiteDir_;
    static Image* plain_;
};
crystals::test::TempDir* BuiltinEffects::suiteDir_ = nullptr;
Image* BuiltinEffects::plain_ = nullptr;

TEST_F(BuiltinEffects, CopyIsTheIdentity) {
    expectMatch(render("copy", {"--effects", "copy"}), plain(), "copy");
}

TEST_F(BuiltinEffects, InvertIsOneMinusColour) {
    expectMatch(render("invert", {"--effects", "invert"}), invert(plain()), "invert");
}

TEST_F(BuiltinEffects, BlurIsTheProgressiveGaussian) {
    expectMatch(render("blur", {"--effects", "blur"}), blur(plain()), "blur");
}

TEST_F(BuiltinEffects, ChainRunsInOrder) {
    expectMatch(render("blur_blur_invert", {"--effects", "blur,blur,invert"}),
                invert(blur(blur(plain()))), "blur_blur_invert");
    expectMatch(render("copy_invert_copy", {"--effects", "copy,invert,copy"}), invert(plain()),
                "copy_invert_copy");
}

// The reference must be able to fail: the blurred and plain pictures differ beyond the
// tolerance.
TEST_F(BuiltinEffects, BlurChangesThePicture) {
    auto r =
        crystals::test::compareImages(blur(plain()), plain(), crystals::test::kGoldenTolerance);
    EXPECT_FALSE(r.passed) << r.summary;
}

}  // namespace
