#include "app/shared/interrupt.hpp"

#include <signal.h>

namespace crystals {
namespace {

// One render loop per process watches the signals.
struct sigaction gPreviousInt, gPreviousTerm;

void record(int signal) {
    recordInterrupt(signal);
}

}  // namespace

InterruptWatch::InterruptWatch() {
    clearInterrupt();
    struct sigaction action {};
    action.sa_handler = record;
    sigemptyset(&action.sa_mask);
    // The loop's calls go on; it checks after each frame, and each wait that could last polls.
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, &gPreviousInt);
    sigaction(SIGTERM, &action, &gPreviousTerm);
}

InterruptWatch::~InterruptWatch() {
    sigaction(SIGINT, &gPreviousInt, nullptr);
    sigaction(SIGTERM, &gPreviousTerm, nullptr);
}

int InterruptWatch::received() const {
    return interruptReceived();
}

}  // namespace crystals
