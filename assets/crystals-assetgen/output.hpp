// Output files: created atomically (a temporary file beside the target, then a rename), with a
// clear error naming the file on any failure.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace assetgen {

// Thrown on any I/O failure; what() names the path.
class OutputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Creates the folder and its parents (a no-op when it exists).
void makeFolder(const std::filesystem::path& folder);

// Writes `bytes` to `path` atomically: readers see the old file or the new one, never a part.
void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes);

}  // namespace assetgen
