// Shared by the resgen tests: temporary folders, whole-file I/O and running the built tool.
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
    int exitCode = -1;  // -1: killed by a signal
    std::string out;
    std::string err;
};
// Runs argv[0] (a path) with the given arguments, in `cwd` if given; stdout and stderr are
// captured through files in a private temporary folder.
RunResult run(const std::vector<std::string>& argv,
              const std::optional<std::filesystem::path>& cwd = std::nullopt);

}  // namespace restest
