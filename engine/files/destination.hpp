// Where an output path leads, by the one policy both programs follow (docs/architecture.md,
// "File outputs"):
// - "-" and the names of our own descriptors (files/descriptor_name.hpp): written through the
//   descriptor, which must be open for writing;
// - a new path or a regular file: replaced (a temporary file beside it, renamed over it);
// - a symbolic link to a regular file: kept, its target replaced that way (as `>` writes
//   through it); a link to nothing is refused, since creating its target is rarely meant;
// - any other existing file (a device, a FIFO, also through a link): written in place, since a
//   rename would replace it;
// - a folder: refused.
#pragma once

#include <filesystem>
#include <string>

namespace files {

struct Destination {
    enum class Kind { replaced, inPlace, descriptor };
    Kind kind;
    std::string label;  // the path as given; "standard output" for "-"
    std::filesystem::path
        path;     // replaced: the file renamed over (a link's target); inPlace: as given
    int fd = -1;  // descriptor
};

// Decides, opening nothing; throws files::Error naming the path ("LABEL: a folder: expected a
// file name", "LABEL: descriptor 7 is not open", ...).
Destination resolveDestination(const std::filesystem::path& path);

}  // namespace files
