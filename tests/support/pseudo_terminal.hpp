// Reading a child's pseudo-terminal: the tests that give a program a terminal for its stderr
// (progress lines, colours) open the master themselves and read here what it wrote.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>

namespace crystals::test {

struct TerminalRead {
    std::optional<int> status;  // nullopt: still running at the deadline (not killed)
    std::string seen;           // everything read from the master
};

// What the child `pid` writes to the terminal whose master is `master`, until it exits or
// `seconds` have passed.
TerminalRead readTerminalUntilExit(int master, pid_t pid, double seconds);

}  // namespace crystals::test
