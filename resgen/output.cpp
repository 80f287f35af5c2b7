// Where archives and extracted entries go: standard output ("-" or no -o) or another descriptor
// named by /dev/stdout, /dev/fd/N, /proc/self/fd/N; a new or regular file replaced atomically
// (through a symbolic link, its target); any other existing file (a device, a FIFO) written in
// place, since a rename would replace it.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "cli.hpp"
#include "res/archive.hpp"
#include "res/io.hpp"

namespace resgen {
namespace {

using WriteFn = std::function<void(int fd, const std::string& label)>;

void refuseTerminal(int fd) {
    if (::isatty(fd))
        throw UsageError(
            "refusing to write binary data to a terminal: redirect standard "
            "output or pass -o FILE");
}

std::string errorText(int err) {
    return std::strerror(err);
}

// A link is kept and its target replaced, as `>` would write through it.
std::filesystem::path replaced(const std::filesystem::path& out) {
    struct stat st {};
    if (::lstat(out.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return out;
    const std::unique_ptr<char, decltype(&std::free)> target(::realpath(out.c_str(), nullptr),
                                                             &std::free);
    if (!target)
        throw res::Error(out.string() + ": cannot resolve the symbolic link: " + errorText(errno));
    return target.get();
}

void writeToDescriptor(int fd, const std::string& label, const WriteFn& write) {
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags < 0) throw res::Error(label + ": descriptor " + std::to_string(fd) + " is not open");
    if ((flags & O_ACCMODE) == O_RDONLY)
        throw res::Error(label + ": descriptor " + std::to_string(fd) +
                         " is open for reading only");
    refuseTerminal(fd);
    write(fd, label);
}

void writeAtomically(const std::filesystem::path& path, const std::string& label,
                     const WriteFn& write) {
    res::AtomicOutput file(path);
    write(file.fd(), label);
    file.commit();
}

void writeInPlace(const std::filesystem::path& path, const std::string& label,
                  const WriteFn& write) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);  // a FIFO waits here
    if (fd < 0) throw res::Error(label + ": cannot open for writing: " + errorText(errno));
    res::FileDescriptor file(fd);
    refuseTerminal(fd);
    write(fd, label);
    file.close(label);
}

}  // namespace

void writeOutput(const std::optional<std::filesystem::path>& out, const WriteFn& write) {
    if (!out || *out == "-") {
        refuseTerminal(STDOUT_FILENO);
        write(STDOUT_FILENO, "standard output");
        return;
    }
    const std::string label = out->string();
    if (const auto fd = res::namedDescriptor(label)) return writeToDescriptor(*fd, label, write);
    struct stat st {};
    if (::stat(out->c_str(), &st) != 0) {
        const int err = errno;
        if (err != ENOENT) throw res::Error(label + ": cannot stat: " + errorText(err));
        if (::lstat(out->c_str(), &st) == 0 && S_ISLNK(st.st_mode))
            throw res::Error(label +
                             ": a symbolic link to a missing file: refusing to create a file "
                             "through it (remove the link, or name its target)");
        writeAtomically(*out, label, write);
    } else if (S_ISREG(st.st_mode)) {
        writeAtomically(replaced(*out), label, write);
    } else if (S_ISDIR(st.st_mode)) {
        throw res::Error(label + ": a folder: expected a file name");
    } else {
        writeInPlace(*out, label, write);
    }
}

}  // namespace resgen
