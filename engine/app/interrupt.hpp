// SIGINT and SIGTERM during a headless sequence: the handler only records the signal; the
// render loop stops after the frame in hand, the outputs finish what is complete, and the
// program exits 128 + the signal (130, 143), as a shell reports a process the signal killed.
#pragma once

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

}  // namespace crystals
