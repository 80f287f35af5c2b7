// An archive as the commands that read one open it, and one entry of it written to a
// descriptor, its CRC-32C checked on the way.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "res/archive.hpp"

namespace resgen {

// ARCHIVE of list, extract, verify and unpack: its table read into memory, its structure
// checked; each entry's data is read (and its checksum checked) as the command needs it.
res::Archive openArchive(std::string_view path);

// Copies entries()[index] to `fd` in chunks (through the archive's descriptor when it is a
// mapped file); throws res::Error if the archive records a different checksum.
void copyEntry(const res::Archive& archive, std::size_t index, int fd, const std::string& label);

}  // namespace resgen
