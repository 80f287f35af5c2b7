// The pure side of a run's progress: where it stands, the text of its lines, and when a line
// for logs is due (app/headless/progress.hpp writes them with the clock).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "cli/progress_option.hpp"

namespace crystals {

struct ProgressCounts {
    uint32_t done = 0;   // frames of the range passed: drawn, or kept
    uint32_t total = 0;  // frames of the range
    // Of `done`, the frames left as they were, not drawn (a resumed piece's files already
    // written): they do not count in frames/s.
    uint32_t kept = 0;
    size_t encoding = 0;  // frames the encoders still hold
    double elapsedSeconds = 0.0;
};

// How the run stands: running, then one of how it ended (the range done, a signal stopped it,
// an error ended it).
enum class ProgressState { Running, Done, Stopped, Failed };

// Frames drawn per second so far; 0 before any.
double framesPerSecond(const ProgressCounts& c);
// At the rate so far, for the frames still to draw and those the encoders hold; nullopt
// while no frame has been drawn.
std::optional<double> secondsLeft(const ProgressCounts& c);

// One line for logs, without the newline, key=value after the word "progress":
// progress frames=45/600 fps=12.30 elapsed_s=3.7 left_s=45.1 encoding=2 kept=0 state=running
// (left_s=unknown while no frame has been drawn).
std::string progressLogLine(const ProgressCounts& c, ProgressState state);
// The terminal's line, redrawn in place: "frame 45/600  12.3 frames/s  45.1 s left  2 encoding".
std::string progressTerminalLine(const ProgressCounts& c);

// When the next line for logs is due: every `period.frames` frames passed, or at each
// multiple of `period.seconds` into the run (at most one line per check).
class ProgressSchedule {
  public:
    explicit ProgressSchedule(ProgressPeriod period)
        : period_(period), nextSeconds_(period.seconds) {}
    // True when a line is due at `c` (the caller writes it, and it counts as written). By
    // frames, no line is due at the last frame: the closing line says it.
    bool due(const ProgressCounts& c);

  private:
    ProgressPeriod period_;
    uint32_t lastDone_ = 0;
    double nextSeconds_;
};

}  // namespace crystals
