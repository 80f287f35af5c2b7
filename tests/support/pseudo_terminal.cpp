#include "support/pseudo_terminal.hpp"

#include <poll.h>
#include <unistd.h>

#include <chrono>

#include "support/process.hpp"

namespace crystals::test {

TerminalRead readTerminalUntilExit(int master, pid_t pid, double seconds) {
    TerminalRead r;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!(r.status = waitFor(pid, 0.0)) && std::chrono::steady_clock::now() < deadline) {
        pollfd p{master, POLLIN, 0};
        if (poll(&p, 1, 100) <= 0) continue;
        char buf[4096];
        const ssize_t n = read(master, buf, sizeof buf);
        if (n > 0) r.seen.append(buf, size_t(n));
    }
    return r;
}

}  // namespace crystals::test
