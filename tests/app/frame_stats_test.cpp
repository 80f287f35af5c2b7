// Frame times and their statistics: the first frame kept apart, the intervals, and the
// percentiles by the nearest rank of frame_stats.hpp (sorted index round(p * (n - 1))).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "app/shared/frame_stats.hpp"

namespace crystals {
namespace {

// 1, 2, ..., n in a shuffled order: the statistics must not depend on it.
std::vector<double> shuffledOneTo(int n) {
    std::vector<double> v(static_cast<size_t>(n));
    std::iota(v.begin(), v.end(), 1.0);
    std::shuffle(v.begin(), v.end(), std::mt19937(7));
    return v;
}

// All five statistics of `samples`.
struct Expected {
    double total, mean, median, p95, p99;
};
void expectStats(const std::vector<double>& samples, const Expected& e) {
    const FrameTimeStats s = frameTimeStats(samples);
    EXPECT_EQ(s.total, e.total);
    EXPECT_EQ(s.mean, e.mean);
    EXPECT_EQ(s.median, e.median);
    EXPECT_EQ(s.p95, e.p95);
    EXPECT_EQ(s.p99, e.p99);
}

TEST(FrameTimeStats, EmptyIsAllZero) {
    expectStats({}, {.total = 0.0, .mean = 0.0, .median = 0.0, .p95 = 0.0, .p99 = 0.0});
}

TEST(FrameTimeStats, OneSampleIsEveryStatistic) {
    expectStats({0.016},
                {.total = 0.016, .mean = 0.016, .median = 0.016, .p95 = 0.016, .p99 = 0.016});
}

TEST(FrameTimeStats, HundredAndOneSamplesHitTheirRanksExactly) {
    // 0..100: index round(p * 100) holds the value p * 100.
    std::vector<double> v = shuffledOneTo(101);
    for (double& x : v) x -= 1.0;
    expectStats(v, {.total = 5050.0, .mean = 50.0, .median = 50.0, .p95 = 95.0, .p99 = 99.0});
}

TEST(FrameTimeStats, EvenSizedSetRoundsTheRankUp) {
    // 20 samples 1..20: median index round(9.5) = 10, p95 round(18.05) = 18, p99 round(18.81) = 19.
    expectStats(shuffledOneTo(20),
                {.total = 210.0, .mean = 10.5, .median = 11.0, .p95 = 19.0, .p99 = 20.0});
}

TEST(FrameTimeStats, SmallSets) {
    // Four samples: median index round(1.5) = 2, p95 round(2.85) = 3.
    const std::vector<double> four{4.0, 1.0, 3.0, 2.0};
    const FrameTimeStats s4 = frameTimeStats(four);
    EXPECT_EQ(s4.median, 3.0);
    EXPECT_EQ(s4.p95, 4.0);
    EXPECT_EQ(s4.p99, 4.0);
    EXPECT_EQ(s4.mean, 2.5);
    // Ten samples 10..100: median index round(4.5) = 5, p95 round(8.55) = 9.
    std::vector<double> ten = shuffledOneTo(10);
    for (double& x : ten) x *= 10.0;
    const FrameTimeStats s10 = frameTimeStats(ten);
    EXPECT_EQ(s10.median, 60.0);
    EXPECT_EQ(s10.p95, 100.0);
    // Two samples: median index round(0.5) = 1.
    const std::vector<double> two{7.0, 3.0};
    EXPECT_EQ(frameTimeStats(two).median, 7.0);
}

TEST(FrameTimeStats, ASlowFrameShowsInP99NotInTheMedian) {
    std::vector<double> v(200, 0.010);
    v[123] = 0.100;
    v[7] = 0.100;
    v[150] = 0.100;  // 3 of 200 slow: index round(0.99 * 199) = 197 is among them
    const FrameTimeStats s = frameTimeStats(v);
    EXPECT_EQ(s.median, 0.010);
    EXPECT_EQ(s.p95, 0.010);
    EXPECT_EQ(s.p99, 0.100);
}

TEST(FrameTimes, FirstFrameIsKeptApartFromTheIntervals) {
    FrameTimes t(10.0, true, 4);
    t.frameDone(10.5);
    EXPECT_EQ(t.first(), 0.5);
    EXPECT_TRUE(t.intervals().empty());
    t.frameDone(10.75);
    t.frameDone(11.0);
    EXPECT_EQ(t.first(), 0.5);
    EXPECT_EQ(t.last(), 11.0);
    ASSERT_EQ(t.intervals().size(), 2u);
    EXPECT_EQ(t.intervals()[0], 0.25);
    EXPECT_EQ(t.intervals()[1], 0.25);
}

TEST(FrameTimes, IntervalsAreKeptOnlyWhenAsked) {
    FrameTimes t(0.0, false);
    EXPECT_EQ(t.last(), 0.0);
    t.frameDone(2.0);
    t.frameDone(3.0);
    t.frameDone(5.0);
    EXPECT_EQ(t.first(), 2.0);
    EXPECT_EQ(t.last(), 5.0);
    EXPECT_TRUE(t.intervals().empty());
}

}  // namespace
}  // namespace crystals
