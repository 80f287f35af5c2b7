#include "support/pseudo_terminal.hpp"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>

#include "support/process.hpp"

namespace crystals::test {

int openTerminalMaster() {
    const int master = posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0) return -1;
    if (grantpt(master) != 0 || unlockpt(master) != 0) {
        ::close(master);
        return -1;
    }
    return master;
}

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

TerminalRead runOnTerminal(const std::vector<std::string>& argv, SpawnOptions options,
                           double seconds) {
    const int master = openTerminalMaster();
    if (master < 0) throw std::runtime_error("no pseudo-terminal could be opened");
    options.errors = ptsname(master);
    pid_t pid = -1;
    try {
        pid = spawn(argv, options);
    } catch (...) {
        ::close(master);
        throw;
    }
    TerminalRead read = readTerminalUntilExit(master, pid, seconds);
    ::close(master);
    if (!read.status) kill(pid);
    return read;
}

}  // namespace crystals::test
