#include "test_display.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "support/process.hpp"

namespace crystals::test {
namespace {

// The process id an X server's lock file names (the X server writes it as ten characters).
pid_t lockHolder(const char* lock) {
    std::ifstream in(lock);
    long pid = 0;
    return in >> pid ? static_cast<pid_t>(pid) : 0;
}

}  // namespace

PrivateXvfb startXvfb() {
    for (int n = 140; n < 200; ++n) {
        // snprintf, not string concatenation: GCC 12 misreports the latter (-Wrestrict).
        char socket[64], lock[64];
        std::snprintf(socket, sizeof socket, "/tmp/.X11-unix/X%d", n);
        std::snprintf(lock, sizeof lock, "/tmp/.X%d-lock", n);
        if (std::filesystem::exists(socket) || std::filesystem::exists(lock)) continue;
        char name[16];
        std::snprintf(name, sizeof name, ":%d", n);
        const pid_t pid = spawn(
            {"Xvfb", name, "-screen", "0", "1920x1080x24", "-nolisten", "tcp", "-noreset"}, {});
        // Ours only when the lock names our server and its socket is there: two tests may
        // start a server for the same free number at once, and the loser's socket check
        // would otherwise find the winner's socket before the loser exits.
        bool ours = false, exited = false;
        for (int i = 0; i < 200 && !ours && !exited; ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            exited = waitFor(pid, 0.0).has_value();
            ours = !exited && lockHolder(lock) == pid && std::filesystem::exists(socket);
        }
        if (!ours) {
            if (!exited) stop(pid);
            continue;  // the number was taken after all, or the server never came up
        }
        return {name, pid};
    }
    throw std::runtime_error("no free X display number for Xvfb in :140..:199");
}

TestDisplay::TestDisplay() {
    if (const char* d = std::getenv("DISPLAY"); d && *d) {
        name_ = d;
        return;
    }
    const PrivateXvfb x = startXvfb();
    name_ = x.name;
    xvfb_ = x.pid;
    setenv("DISPLAY", name_.c_str(), 1);
}

TestDisplay::~TestDisplay() {
    if (xvfb_ > 0) {
        stop(xvfb_);
        unsetenv("DISPLAY");
    }
}

}  // namespace crystals::test
