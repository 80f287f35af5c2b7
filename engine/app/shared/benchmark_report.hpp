// --benchmark's one JSON object: frame-time statistics and what they were measured with.
#pragma once

#include <cstdint>
#include <string>

#include "app/shared/frame_stats.hpp"
#include "cli/options.hpp"

namespace crystals {

// What a run measured besides its options: the device and the sample count used (--msaa may
// have been rounded to a supported one).
struct BenchmarkSetup {
    std::string device;
    uint32_t samples = 1;
};

// One line: {"frames": N, "mean_ms": ..., "version": ...}. `times` holds the warm-up frame as
// its first and one interval per timed frame.
std::string benchmarkJson(const FrameTimes& times, const Options& o, const BenchmarkSetup& setup);

}  // namespace crystals
