#include "core/interrupt_flag.hpp"

#include <csignal>

namespace crystals {
namespace {

// A signal handler can only reach static storage.
volatile std::sig_atomic_t gReceived = 0;

}  // namespace

int interruptReceived() noexcept {
    return gReceived;
}

void recordInterrupt(int signal) noexcept {
    gReceived = signal;
}

void clearInterrupt() noexcept {
    gReceived = 0;
}

}  // namespace crystals
