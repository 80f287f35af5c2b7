// SIGINT and SIGTERM during a headless sequence: the handler only records the signal; the
// render loop stops after the frame in hand, the outputs finish what is complete, and the
// program exits 128 + the signal (130, 143), as a shell reports a process the signal killed.
// A wait that could last (a pipe to an encoder that stopped reading, an encoder that does not
// exit) polls the signal and ends with Interrupted, so that a signal ends any run at once.
#pragma once

#include <exception>

namespace crystals {

class InterruptWatch {
  public:
    // Installs the handlers; the destructor restores the previous ones.
    InterruptWatch();
    ~InterruptWatch();
    InterruptWatch(const InterruptWatch&) = delete;
    InterruptWatch& operator=(const InterruptWatch&) = delete;

    // The signal received since construction, or 0.
    int received() const;
};

// The signal the current InterruptWatch received, or 0 (also when there is none): for the
// encoder threads, which poll it.
int interruptReceived();

// Thrown by a wait that a signal ended.
class Interrupted : public std::exception {
  public:
    const char* what() const noexcept override { return "interrupted by a signal"; }
};

}  // namespace crystals
