#include "files/descriptor_name.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <charconv>

#include "files/error.hpp"

namespace files {

std::optional<int> namedDescriptor(std::string_view path) {
    if (path == "-" || path == "/dev/stdout") return STDOUT_FILENO;
    if (path == "/dev/stderr") return STDERR_FILENO;
    for (const std::string_view prefix : {"/dev/fd/", "/proc/self/fd/"}) {
        if (!path.starts_with(prefix)) continue;
        const std::string_view digits = path.substr(prefix.size());
        if (digits.empty() || digits[0] < '0' || digits[0] > '9')
            continue;  // from_chars takes "-1"
        int fd = -1;
        const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), fd);
        if (ec == std::errc() && end == digits.data() + digits.size()) return fd;
    }
    return std::nullopt;
}

std::string outputLabel(std::string_view path) {
    return path == "-" ? std::string("standard output") : std::string(path);
}

void checkWritableDescriptor(int fd, const std::string& label) {
    const int flags = ::fcntl(fd, F_GETFL);
    const std::string descriptor = "descriptor " + std::to_string(fd);
    if (flags < 0)
        throw Error(label + ": " + descriptor + " is not open", descriptor + " is not open");
    if ((flags & O_ACCMODE) == O_RDONLY)
        throw Error(label + ": " + descriptor + " is open for reading only",
                    descriptor + " is open for reading only");
}

}  // namespace files
