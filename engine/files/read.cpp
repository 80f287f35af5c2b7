#include "files/read.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include "files/error.hpp"

namespace files {

FileDescriptor openForReading(const std::filesystem::path& path) {
    // O_NONBLOCK: opening a FIFO with no writer would wait for one. Reads of regular files
    // ignore the flag; it is cleared all the same.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) fail(path.string(), "cannot open", errno);
    FileDescriptor owned(fd);
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0)
        fail(path.string(), "cannot set blocking mode", errno);
    return owned;
}

std::string notRegularFile(const std::filesystem::path& path, unsigned mode) {
    const char* kind = S_ISDIR(mode)    ? "a directory"
                       : S_ISFIFO(mode) ? "a FIFO"
                       : S_ISCHR(mode)  ? "a character device"
                       : S_ISBLK(mode)  ? "a block device"
                       : S_ISSOCK(mode) ? "a socket"
                                        : "not a plain file";
    return path.string() + ": not a regular file (" + kind + "); expected a regular file";
}

FileDescriptor openRegularFile(const std::filesystem::path& path, std::uint64_t maxBytes,
                               std::uint64_t& size) {
    FileDescriptor fd = openForReading(path);
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0) fail(path.string(), "cannot stat", errno);
    if (!S_ISREG(st.st_mode)) throw Error(notRegularFile(path, st.st_mode));
    size = static_cast<std::uint64_t>(st.st_size);
    if (size > maxBytes)
        throw Error(path.string() + ": " + std::to_string(size) + " bytes, beyond the limit of " +
                    std::to_string(maxBytes) + " bytes");
    return fd;
}

std::vector<std::byte> readRegularFile(const std::filesystem::path& path, std::uint64_t maxBytes) {
    std::uint64_t size = 0;
    const FileDescriptor fd = openRegularFile(path, maxBytes, size);
    std::vector<std::byte> bytes(static_cast<std::size_t>(size));
    for (std::size_t done = 0; done < bytes.size();) {
        const ssize_t n =
            ::pread(fd.get(), bytes.data() + done, bytes.size() - done, static_cast<off_t>(done));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) fail(path.string(), "read failed at byte " + std::to_string(done), errno);
        if (n == 0)
            throw Error(path.string() + ": file ended at byte " + std::to_string(done) + " of " +
                        std::to_string(size) + " (did it change while read?)");
        done += static_cast<std::size_t>(n);
    }
    return bytes;
}

}  // namespace files
