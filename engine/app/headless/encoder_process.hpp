// A child program fed on its standard input (ffmpeg encoding a video): its standard error kept
// in memory to quote when it fails, every write and every wait bounded by the interrupt flag
// (app/shared/interrupt.hpp), so that an encoder that stops reading or never exits cannot hold a
// run.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/non_copyable.hpp"

namespace crystals {

class EncoderProcess : NonMovable {
  public:
    // Starts argv[0] (a path) in a process group of its own, standard output to /dev/null.
    // Throws crystals::Error naming the program.
    explicit EncoderProcess(const std::vector<std::string>& argv);
    // Unless finished: stop().
    ~EncoderProcess();

    // Writes all of `bytes`; 0, or the errno when the child stopped reading (EPIPE: it
    // ended). Throws Interrupted on SIGINT or SIGTERM.
    int feed(std::span<const uint8_t> bytes);
    // Closes its input and waits for it to exit: its wait status. Throws Interrupted.
    int finish();
    // Closes its input, gives it a short grace period to exit, then kills it; reaped.
    void stop();
    // The last `count` lines it wrote to its standard error, joined by "; " ("" when silent).
    std::string lastErrorLines(size_t count) const;

  private:
    void closeInput();

    pid_t pid_ = -1;
    int input_ = -1;   // the child's standard input, non-blocking
    int errors_ = -1;  // a memory file holding its standard error
};

// "exit status 1", "killed by signal 9 (Killed)" for a wait status.
std::string waitStatusText(int status);

}  // namespace crystals
