// Golden images on lavapipe: each case of golden_cases.txt rendered headless under validation
// and compared with its committed golden. Each case runs in its own temporary folder; on
// failure it is kept, with the actual, expected and difference images in it.
#include <gtest/gtest.h>

#include <filesystem>

#include "golden_cases.hpp"
#include "headless_run.hpp"
#include "support/image_compare.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using crystals::test::GoldenCase;

namespace {

// Per-pixel threshold 24/255 and at most 0.5% of pixels over it, PSNR >= 30 dB: a Mesa update
// moves edges by a pixel and colours by a few units; a wrong light, colour, axis or effect
// changes far more than 0.5% of a 320x180 frame (the crystals alone cover about 8%).
const crystals::test::Tolerance kTolerance{24, 0.005, 30.0};

std::vector<GoldenCase> cases() {
    return crystals::test::loadGoldenCases(CRYSTALS_GOLDEN_CASES);
}

class Golden : public testing::TestWithParam<GoldenCase> {
  protected:
    crystals::test::TempDir dir_;
};

TEST_P(Golden, MatchesUnderValidation) {
    const GoldenCase& c = GetParam();
    const auto run = crystals::test::runHeadless(dir_.path(), c.name, "320x180", c.args);
    ASSERT_EQ(run.status, 0) << run.log;
    EXPECT_EQ(run.log.find("[warning]"), std::string::npos) << run.log;
    EXPECT_EQ(run.log.find("[error]"), std::string::npos) << run.log;

    const fs::path golden = fs::path(CRYSTALS_GOLDEN_DIR) / (c.name + ".png");
    ASSERT_TRUE(fs::exists(golden)) << golden << " is missing: run scripts/regen-goldens";
    auto actual = crystals::test::loadPng(run.out);
    auto expected = crystals::test::loadPng(golden);
    auto result = crystals::test::compareImages(actual, expected, kTolerance);
    if (!result.passed) {
        crystals::test::writeFailureImages(dir_.path(), c.name, actual, expected);
        ADD_FAILURE() << c.name << ": " << result.summary;
    }
}

INSTANTIATE_TEST_SUITE_P(Lavapipe, Golden, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<GoldenCase>& info) {
                             return info.param.name;
                         });

// The tolerance must be able to fail: every golden differs from every other beyond it.
TEST(GoldenTolerance, DistinctCasesDoNotMatchEachOther) {
    const auto all = cases();
    for (size_t i = 0; i < all.size(); ++i)
        for (size_t j = i + 1; j < all.size(); ++j) {
            const fs::path a = fs::path(CRYSTALS_GOLDEN_DIR) / (all[i].name + ".png");
            const fs::path b = fs::path(CRYSTALS_GOLDEN_DIR) / (all[j].name + ".png");
            if (!fs::exists(a) || !fs::exists(b)) continue;
            // copy is the identity effect and MSAA only smooths edges: those pairs look alike.
            auto names = all[i].name + "/" + all[j].name;
            if (names == "first_frame/copy" || names == "first_frame/msaa4" ||
                names == "copy/msaa4")
                continue;
            auto r = crystals::test::compareImages(crystals::test::loadPng(a),
                                                   crystals::test::loadPng(b), kTolerance);
            EXPECT_FALSE(r.passed) << names << " match within the tolerance: " << r.summary;
        }
}

// MSAA took effect: edges change, and nothing else does.
TEST(GoldenTolerance, MsaaSmoothsEdgesOnly) {
    const fs::path dir(CRYSTALS_GOLDEN_DIR);
    auto r = crystals::test::compareImages(crystals::test::loadPng(dir / "msaa4.png"),
                                           crystals::test::loadPng(dir / "first_frame.png"),
                                           {24, 0.05, 20.0});
    EXPECT_TRUE(r.passed) << r.summary;
    EXPECT_GT(r.maxDiff, 24.0) << r.summary;
}

}  // namespace
