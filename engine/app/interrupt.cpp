#include "app/interrupt.hpp"

#include <signal.h>

namespace crystals {
namespace {

// A signal handler can only reach static storage; one render loop per process watches it.
volatile sig_atomic_t gReceived = 0;
struct sigaction gPreviousInt, gPreviousTerm;

void record(int signal) {
    gReceived = signal;
}

}  // namespace

InterruptWatch::InterruptWatch() {
    gReceived = 0;
    struct sigaction action {};
    action.sa_handler = record;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;  // the loop's waits and writes go on; it checks after each frame
    sigaction(SIGINT, &action, &gPreviousInt);
    sigaction(SIGTERM, &action, &gPreviousTerm);
}

InterruptWatch::~InterruptWatch() {
    sigaction(SIGINT, &gPreviousInt, nullptr);
    sigaction(SIGTERM, &gPreviousTerm, nullptr);
}

int InterruptWatch::received() const {
    return gReceived;
}

int interruptReceived() {
    return gReceived;
}

}  // namespace crystals
