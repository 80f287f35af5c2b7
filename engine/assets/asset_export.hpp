// The embedded assets written out as files (crystals --export-assets DIR): a starting point
// for a mod, packed again by `resgen -o mod.res -C DIR $(cd DIR && find . -type f)`.
#pragma once

#include <cstddef>
#include <filesystem>

namespace crystals {

// Writes every entry of the embedded archive as DIR/NAME, creating folders; each file under a
// temporary name renamed into place, so none is ever half-written. Returns the count. Throws
// crystals::Error naming DIR when it exists and is not an empty folder (before writing
// anything), and naming the file that cannot be written.
size_t exportEmbeddedAssets(const std::filesystem::path& dir);

}  // namespace crystals
