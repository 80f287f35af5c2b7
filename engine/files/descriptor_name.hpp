// The names that mean a descriptor this process already has: "-" (standard output),
// "/dev/stdout", "/dev/stderr", "/dev/fd/N" and "/proc/self/fd/N". The one place that knows
// this syntax. An output must write through such a descriptor: opening the name anew would
// lose its offset and O_APPEND (`3>>log`) and fails for sockets; renaming over it would
// replace the file the shell opened.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace files {

std::optional<int> namedDescriptor(std::string_view path);

// How messages name the output: "standard output" for "-", else the path as given.
std::string outputLabel(std::string_view path);

// Throws files::Error "LABEL: descriptor N is not open" or "... is open for reading only".
void checkWritableDescriptor(int fd, const std::string& label);

}  // namespace files
