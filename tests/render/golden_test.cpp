// Golden images on lavapipe: each case of golden_cases.txt rendered headless under validation
// and compared with its committed golden under the one golden tolerance. Each case runs in its
// own temporary folder; on failure it is kept, with the actual, expected and difference images
// in it.
#include <gtest/gtest.h>

#include <filesystem>

#include "golden_cases.hpp"
#include "headless_run.hpp"
#include "support/image_compare.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
namespace t = crystals::test;
using t::GoldenCase;

namespace {

std::vector<GoldenCase> cases() {
    return t::loadGoldenCases(CRYSTALS_GOLDEN_CASES);
}

t::Image golden(const std::string& name) {
    return t::loadPng(fs::path(CRYSTALS_GOLDEN_DIR) / (name + ".png"));
}

class Golden : public testing::TestWithParam<GoldenCase> {
  protected:
    t::TempDir dir_;
};

TEST_P(Golden, MatchesUnderValidation) {
    const GoldenCase& c = GetParam();
    const auto run = t::runHeadless(dir_.path(), c.name, "320x180", c.args);
    ASSERT_EQ(run.status, 0) << run.log;
    EXPECT_EQ(run.log.find("[warning]"), std::string::npos) << run.log;
    EXPECT_EQ(run.log.find("[error]"), std::string::npos) << run.log;

    ASSERT_TRUE(fs::exists(fs::path(CRYSTALS_GOLDEN_DIR) / (c.name + ".png")))
        << c.name << ".png is missing: run scripts/regen-goldens";
    const t::Image actual = t::loadPng(run.out);
    const t::Image expected = golden(c.name);
    const auto result = t::compareImages(actual, expected, t::kGoldenTolerance);
    if (!result.passed) {
        t::writeFailureImages(dir_.path(), c.name, actual, expected);
        ADD_FAILURE() << c.name << ": " << result.summary;
    }
    // The tolerance is tight enough to notice this very render three levels brighter or darker.
    for (int levels : {3, -3})
        EXPECT_FALSE(
            t::compareImages(t::shifted(actual, levels), expected, t::kGoldenTolerance).passed)
            << c.name << " shifted by " << levels << " levels still matches";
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
            const std::string names = all[i].name + "/" + all[j].name;
            const t::Image a = golden(all[i].name), b = golden(all[j].name);
            // copy is the identity effect: its picture is the unprocessed one, pixel for pixel.
            if (names == "first_frame/copy") {
                EXPECT_EQ(a.rgba, b.rgba) << names << " differ";
                continue;
            }
            const auto r = t::compareImages(a, b, t::kGoldenTolerance);
            EXPECT_FALSE(r.passed) << names << " match within the tolerance: " << r.summary;
        }
}

}  // namespace
