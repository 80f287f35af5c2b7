// Frame times and their statistics, for --benchmark and the window's closing line.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace crystals {

// The moments frames finish, in any unit: the first frame's time since the start is kept
// apart (it includes the warm-up), then each frame's time since the one before. The intervals
// (8 bytes a frame, for ever) are kept only when `keepIntervals`: for the statistics that need
// them all (exact percentiles); `expectedFrames` reserves room for that many.
class FrameTimes {
  public:
    FrameTimes(double start, bool keepIntervals, size_t expectedFrames = 0);
    void frameDone(double now);

    double first() const { return first_; }
    double last() const { return last_; }  // when the latest frame finished
    std::span<const double> intervals() const { return intervals_; }  // empty unless kept

  private:
    double last_;
    double first_ = 0.0;
    bool started_ = false;
    bool keep_;
    std::vector<double> intervals_;
};

struct FrameTimeStats {
    double total = 0.0, mean = 0.0;
    double median = 0.0, p95 = 0.0, p99 = 0.0;  // nearest rank, rounded
};

// All zero when `times` is empty.
FrameTimeStats frameTimeStats(std::span<const double> times);

}  // namespace crystals
