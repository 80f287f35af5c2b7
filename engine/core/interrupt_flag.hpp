// The signal (SIGINT, SIGTERM) that asked a run to stop: recorded by the handler that
// app/shared/interrupt installs, read by every wait that could last, in whatever layer it is (a
// FIFO that has no reader, a pipe that is full, an encoder that does not exit), so that no wait
// holds a signal off. Without a handler installed it stays 0 and such waits wait as before.
#pragma once

#include <exception>

namespace crystals {

// The signal recorded since the last clearInterrupt(), or 0.
int interruptReceived() noexcept;
// Async-signal-safe: called by the handler.
void recordInterrupt(int signal) noexcept;
void clearInterrupt() noexcept;

// Thrown by a wait that a signal ended.
class Interrupted : public std::exception {
  public:
    const char* what() const noexcept override { return "interrupted by a signal"; }
};

}  // namespace crystals
