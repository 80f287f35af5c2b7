// --msaa takes effect: the first frame rendered with 4 samples and with 1 differs beyond the
// golden tolerance, and only at the edges of the single-sample picture; where that picture is
// flat, the two match.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "headless_run.hpp"
#include "support/image_compare.hpp"
#include "support/temp_dir.hpp"

namespace t = crystals::test;

namespace {

// The largest difference in R, G or B between pixel `i` of `a` and pixel `j` of `b`.
int difference(const t::Image& a, size_t i, const t::Image& b, size_t j) {
    int d = 0;
    for (size_t c = 0; c < 3; ++c)
        d = std::max(d, std::abs(int{a.rgba[i * 4 + c]} - int{b.rgba[j * 4 + c]}));
    return d;
}

// Some 8-neighbour of (x, y) differs from it by more than `threshold`.
bool atAnEdge(const t::Image& image, uint32_t x, uint32_t y, int threshold) {
    const size_t here = size_t{y} * image.width + x;
    for (uint32_t ny = y > 0 ? y - 1 : 0; ny <= std::min(y + 1, image.height - 1); ++ny)
        for (uint32_t nx = x > 0 ? x - 1 : 0; nx <= std::min(x + 1, image.width - 1); ++nx)
            if (difference(image, here, image, size_t{ny} * image.width + nx) > threshold)
                return true;
    return false;
}

t::Image render(const std::filesystem::path& dir, const std::string& samples) {
    const auto run = t::runHeadless(dir, "msaa" + samples, "320x180", {"--msaa", samples});
    EXPECT_EQ(run.status, 0) << run.log;
    EXPECT_EQ(run.log.find("[warning]"), std::string::npos) << run.log;
    return t::loadPng(run.out);
}

TEST(Msaa, FourSamplesChangeTheEdgesAndNothingElse) {
    const t::TempDir dir;
    const t::Image single = render(dir.path(), "1");
    const t::Image multi = render(dir.path(), "4");
    ASSERT_EQ(single.rgba.size(), multi.rgba.size());

    const auto r = t::compareImages(multi, single, t::kGoldenTolerance);
    EXPECT_FALSE(r.passed) << "--msaa 4 made no difference: " << r.summary;

    const int threshold = t::kGoldenTolerance.perPixelThreshold;
    size_t flat = 0, changedEdges = 0;
    int largestFlat = 0;
    for (uint32_t y = 0; y < single.height; ++y)
        for (uint32_t x = 0; x < single.width; ++x) {
            const size_t i = size_t{y} * single.width + x;
            const int d = difference(multi, i, single, i);
            if (atAnEdge(single, x, y, threshold)) {
                changedEdges += d > threshold;
            } else {
                ++flat;
                largestFlat = std::max(largestFlat, d);
            }
        }
    const double pixels = double(single.width) * single.height;
    // Measured on lavapipe: 1.4% of the pixels change (all at edges), 36% are flat.
    EXPECT_GT(changedEdges / pixels, 0.005) << "the edges are not smoothed";
    EXPECT_GT(flat / pixels, 0.2) << "too little of the picture is flat to compare";
    EXPECT_LE(largestFlat, threshold) << "MSAA changed a pixel away from every edge";
}

}  // namespace
