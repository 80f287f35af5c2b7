// SIGINT and SIGTERM during a headless sequence: the handler only records the signal; the
// render loop stops after the frame in hand, the outputs finish what is complete, and the
// program exits 128 + the signal (130, 143), as a shell reports a process the signal killed.
// A wait that could last (a FIFO without a reader, a pipe or device that takes no more, an
// encoder that stopped reading or does not exit) polls the signal (core/interrupt_flag.hpp)
// and ends with Interrupted, so that a signal ends any run at once.
#pragma once

#include "core/interrupt_flag.hpp"  // interruptReceived(), Interrupted
#include "core/non_copyable.hpp"

namespace crystals {

class InterruptWatch : NonMovable {
  public:
    // Installs the handlers; the destructor restores the previous ones.
    InterruptWatch();
    ~InterruptWatch();

    // The signal received since construction, or 0.
    int received() const;
};

}  // namespace crystals
