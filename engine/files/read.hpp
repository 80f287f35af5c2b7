// Reading files: without blocking on a FIFO, regular files only, at most a given size. Every
// failure is a files::Error naming the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "files/descriptor.hpp"

namespace files {

// Never blocks (a FIFO without a writer opens at once; the caller's fstat then refuses it).
FileDescriptor openForReading(const std::filesystem::path& path);

// "PATH: not a regular file (a FIFO); expected a regular file", for a stat's st_mode.
std::string notRegularFile(const std::filesystem::path& path, unsigned mode);

// A regular file opened for reading, its size in `size`: anything else (a directory, a FIFO,
// a device such as /dev/zero) and a file of more than `maxBytes` are refused, naming the file,
// the kind or the limit.
FileDescriptor openRegularFile(const std::filesystem::path& path, std::uint64_t maxBytes,
                               std::uint64_t& size);
// The whole of such a file, copied: what is read cannot change when the file does.
std::vector<std::byte> readRegularFile(const std::filesystem::path& path, std::uint64_t maxBytes);

}  // namespace files
