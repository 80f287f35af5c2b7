// A child's pseudo-terminal: the tests that give a program a terminal for its stderr (progress
// lines, colours) open the master here and read what it wrote.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

#include "support/process.hpp"

namespace crystals::test {

struct TerminalRead {
    std::optional<int> status;  // nullopt: still running at the deadline (not killed)
    std::string seen;           // everything read from the master
};

// A new pseudo-terminal's master, granted and unlocked (its slave is ptsname(master)); -1 when
// none can be opened.
int openTerminalMaster();

// What the child `pid` writes to the terminal whose master is `master`, until it exits or
// `seconds` have passed.
TerminalRead readTerminalUntilExit(int master, pid_t pid, double seconds);

// `argv` run with its stderr on a pseudo-terminal of its own (`options.errors`), what it writes
// there read until it exits or `seconds` have passed: then it is killed (status nullopt).
// Throws std::runtime_error when no pseudo-terminal can be opened.
TerminalRead runOnTerminal(const std::vector<std::string>& argv, SpawnOptions options,
                           double seconds);

}  // namespace crystals::test
