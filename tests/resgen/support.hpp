// Shared by the resgen tests: temporary folders, whole-file I/O and running the built tool.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace restest {

// A fresh folder under the system's temporary folder, removed with everything in it.
class TempDir {
  public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::filesystem::path& p) const { return path_ / p; }

  private:
    std::filesystem::path path_;
};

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
