#include "app/headless/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <thread>

#include "app/headless/sequence_output.hpp"

namespace crystals {
namespace {

// One write per line, so that log lines from other threads do not cut into it.
void writeLine(const std::string& line) {
    const std::string text = line + '\n';
    std::fwrite(text.data(), 1, text.size(), stderr);
    std::fflush(stderr);
}

}  // namespace

Progress::Progress(uint32_t total, std::optional<ProgressPeriod> period)
    : total_(total),
      mode_(period                       ? Mode::Lines
            : isatty(STDERR_FILENO) == 1 ? Mode::Terminal
                                         : Mode::Off),
      start_(Clock::now()) {
    if (period) schedule_.emplace(*period);
}

Progress::~Progress() {
    if (mode_ != Mode::Off && !closed_) close(done_, encoding_, ProgressState::Failed);
}

ProgressCounts Progress::counts(uint32_t done, size_t encoding) const {
    const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    return {.done = done,
            .total = total_,
            .kept = kept_,
            .encoding = encoding,
            .elapsedSeconds = seconds};
}

void Progress::update(uint32_t done, size_t encoding) {
    done_ = done;
    encoding_ = encoding;
    if (mode_ == Mode::Off) return;
    const ProgressCounts c = counts(done, encoding);
    if (mode_ == Mode::Terminal)
        drawTerminal(c);
    else if (schedule_->due(c))
        writeLine(progressLogLine(c, ProgressState::Running));
}

void Progress::frameKept(uint32_t done, size_t encoding) {
    ++kept_;
    update(done, encoding);
}

void Progress::drawTerminal(const ProgressCounts& c) {
    const std::string line = progressTerminalLine(c);
    // Spaces over what a longer line before left.
    const int n = int(line.size());
    const int width = std::max(n, width_);
    width_ = n;
    std::fprintf(stderr, "\r%-*s", width, line.c_str());
}

void Progress::countDown(uint32_t done, const SequenceOutput& output) {
    if (mode_ == Mode::Off) return;
    while (output.pending() > 0) {
        update(done, output.pending());
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
}

void Progress::end(uint32_t done) {
    if (mode_ == Mode::Off || closed_) return;
    close(done, 0, ProgressState::Done);
}

void Progress::stop(uint32_t done, size_t encoding) {
    if (mode_ == Mode::Off || closed_) return;
    close(done, encoding, ProgressState::Stopped);
}

void Progress::close(uint32_t done, size_t encoding, ProgressState state) {
    closed_ = true;
    if (mode_ == Mode::Lines) {
        writeLine(progressLogLine(counts(done, encoding), state));
        return;
    }
    // The terminal line as it stands, then ended; after a signal without the encoders' count.
    drawTerminal(counts(done, 0));
    std::fputc('\n', stderr);
}

}  // namespace crystals
