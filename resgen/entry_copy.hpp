// Writes one entry of an archive to a descriptor, checking its CRC-32C on the way.
#pragma once

#include <cstddef>
#include <string>

#include "res/archive.hpp"

namespace resgen {

// Copies entries()[index] to `fd` in chunks (through the archive's descriptor when it is a
// mapped file); throws res::Error if the archive records a different checksum.
void copyEntry(const res::Archive& archive, std::size_t index, int fd, const std::string& label);

}  // namespace resgen
