// A headless run's progress on standard error. Asked for (--progress PERIOD or
// CRYSTALS_PROGRESS): one line for logs per period and a closing one, wherever standard error
// goes. Not asked: on a terminal one line redrawn in place (frames of the range, frames/s, time
// left, the frames the encoders still hold); in a file or a pipe nothing. Every run that shows
// progress ends it with exactly one closing line: done, stopped by a signal, or failed (an
// error ended it: written when the Progress goes without end() or stop(), before the error).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "app/headless/progress_line.hpp"
#include "cli/progress_option.hpp"
#include "core/non_copyable.hpp"

namespace crystals {

class SequenceOutput;

class Progress : NonMovable {
  public:
    Progress(uint32_t total, std::optional<ProgressPeriod> period);
    // Not closed by end() or stop(): an error ends the run, the closing line says "failed".
    ~Progress();

    // `done` frames of the range passed (drawn or kept); the encoders hold `encoding`.
    void update(uint32_t done, size_t encoding);
    // The hook for a run that leaves a frame as it was (its file already complete): counts it
    // as kept (not in frames/s), then as update().
    void frameKept(uint32_t done, size_t encoding);
    // After the last frame: the encoders' count down to none (lines while they drain).
    void countDown(uint32_t done, const SequenceOutput& output);
    // The output complete: the closing line (state=done), so that the output's "wrote ..."
    // line starts a line of its own.
    void end(uint32_t done);
    // A signal stopped the run: the closing line (state=stopped), unless end() wrote one.
    void stop(uint32_t done, size_t encoding);

  private:
    enum class Mode { Off, Terminal, Lines };
    using Clock = std::chrono::steady_clock;

    ProgressCounts counts(uint32_t done, size_t encoding) const;
    void drawTerminal(const ProgressCounts& c);
    void close(uint32_t done, size_t encoding, ProgressState state);

    uint32_t total_;
    Mode mode_;
    std::optional<ProgressSchedule> schedule_;
    Clock::time_point start_;
    uint32_t kept_ = 0;
    uint32_t done_ = 0;  // as last reported, for the closing line of a failed run
    size_t encoding_ = 0;
    int width_ = 0;  // of the terminal line drawn last
    bool closed_ = false;
};

}  // namespace crystals
