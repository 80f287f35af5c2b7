#include "app/shared/frame_stats.hpp"

#include <algorithm>
#include <numeric>

namespace crystals {

FrameTimes::FrameTimes(double start, bool keepIntervals, size_t expectedFrames)
    : last_(start), keep_(keepIntervals) {
    if (keep_) intervals_.reserve(expectedFrames);
}

void FrameTimes::frameDone(double now) {
    if (started_) {
        if (keep_) intervals_.push_back(now - last_);
    } else {
        first_ = now - last_;
    }
    started_ = true;
    last_ = now;
}

FrameTimeStats frameTimeStats(std::span<const double> times) {
    if (times.empty()) return {};
    std::vector<double> sorted(times.begin(), times.end());
    std::sort(sorted.begin(), sorted.end());
    auto percentile = [&](double p) {
        const size_t i = static_cast<size_t>(p * double(sorted.size() - 1) + 0.5);
        return sorted[std::min(i, sorted.size() - 1)];
    };
    FrameTimeStats stats;
    stats.total = std::accumulate(sorted.begin(), sorted.end(), 0.0);
    stats.mean = stats.total / double(sorted.size());
    stats.median = percentile(0.5);
    stats.p95 = percentile(0.95);
    stats.p99 = percentile(0.99);
    return stats;
}

}  // namespace crystals
