// Shared by the tests of the RES library and of the resgen tool: temporary folders, whole-file I/O
// and running a built tool.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"

namespace restest {

using crystals::test::TempDir;

std::vector<std::byte> bytesOf(std::string_view s);
std::vector<std::byte> readFile(const std::filesystem::path& p);
void writeFile(const std::filesystem::path& p, std::span<const std::byte> data);
void writeFile(const std::filesystem::path& p, std::string_view text);
std::vector<std::byte> randomBytes(std::size_t n, unsigned seed);

struct RunResult {
    int exitCode = -1;  // -1: killed by a signal; crystals::test::kTimedOut after the time-out
    std::string out;
    std::string err;
};
// Runs argv[0] with the given arguments, in `cwd` if given, through crystals::test::capture
// (stdout and stderr apart; a run past its time-out is killed and fails the test).
RunResult run(const std::vector<std::string>& argv,
              const std::optional<std::filesystem::path>& cwd = std::nullopt);

// Whether `text` holds `part`.
inline bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

}  // namespace restest
