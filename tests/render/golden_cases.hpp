// The golden-image cases of golden_cases.txt, shared by the render tests.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace crystals::test {

struct GoldenCase {
    std::string name;
    std::vector<std::string> args;
};
// How GoogleTest prints a case (in test listings, and so in ctest's names): its name.
inline void PrintTo(const GoldenCase& c, std::ostream* out) { *out << c.name; }

std::vector<GoldenCase> loadGoldenCases(const std::string& path);

// Starts `command` (argv) with stdout and stderr sent to `logPath`; returns its pid, or -1
// when it could not be started.
int spawnProgram(const std::vector<std::string>& command, const std::string& logPath);
// Runs `command` as spawnProgram does and waits; returns the exit status, or -1 when the
// program could not be started or was killed.
int runProgram(const std::vector<std::string>& command, const std::string& logPath);
std::string readFile(const std::string& path);

}  // namespace crystals::test
