#include "app/headless/progress_line.hpp"

#include <cmath>
#include <cstdio>

namespace crystals {
namespace {

const char* stateName(ProgressState state) {
    switch (state) {
        case ProgressState::Running:
            return "running";
        case ProgressState::Done:
            return "done";
        case ProgressState::Stopped:
            return "stopped";
        case ProgressState::Failed:
            return "failed";
    }
    return "?";
}

}  // namespace

double framesPerSecond(const ProgressCounts& c) {
    const uint32_t drawn = c.done - c.kept;
    return c.elapsedSeconds > 0.0 ? drawn / c.elapsedSeconds : 0.0;
}

std::optional<double> secondsLeft(const ProgressCounts& c) {
    const double fps = framesPerSecond(c);
    if (!(fps > 0.0)) return std::nullopt;
    return (double(c.total - c.done) + double(c.encoding)) / fps;
}

std::string progressLogLine(const ProgressCounts& c, ProgressState state) {
    char left[32] = "unknown";
    if (const auto s = secondsLeft(c)) std::snprintf(left, sizeof left, "%.1f", *s);
    char line[256];
    std::snprintf(line, sizeof line,
                  "progress frames=%u/%u fps=%.2f elapsed_s=%.1f left_s=%s encoding=%zu kept=%u "
                  "state=%s",
                  c.done, c.total, framesPerSecond(c), c.elapsedSeconds, left, c.encoding, c.kept,
                  stateName(state));
    return line;
}

std::string progressTerminalLine(const ProgressCounts& c) {
    char line[160];
    int n = std::snprintf(line, sizeof line, "frame %u/%u  %.1f frames/s  %.1f s left", c.done,
                          c.total, framesPerSecond(c), secondsLeft(c).value_or(0.0));
    if (c.encoding > 0 && n > 0 && size_t(n) < sizeof line)
        std::snprintf(line + n, sizeof line - size_t(n), "  %zu encoding", c.encoding);
    return line;
}

bool ProgressSchedule::due(const ProgressCounts& c) {
    if (period_.unit == ProgressPeriod::Unit::Frames) {
        if (c.done >= c.total || uint64_t{c.done} < uint64_t{lastDone_} + period_.frames)
            return false;
        lastDone_ = c.done;
        return true;
    }
    if (c.elapsedSeconds < nextSeconds_) return false;
    // The next one at the next multiple of the period: a slow frame skips lines, not shifts them.
    nextSeconds_ = (std::floor(c.elapsedSeconds / period_.seconds) + 1.0) * period_.seconds;
    return true;
}

}  // namespace crystals
