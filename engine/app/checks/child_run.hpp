// This program run again as a child (--self-check draws each case in a process of its own, as
// the golden tests do): /proc/self/exe with arguments, its output into a log file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace crystals {

// The child's exit status (128 + N when signal N ended it). Throws crystals::Error when it
// cannot be started.
int runSelf(const std::vector<std::string>& args, const std::filesystem::path& log);

// The last `lines` lines of a file, for a failed child's message.
std::string lastLines(const std::filesystem::path& file, size_t lines);

}  // namespace crystals
