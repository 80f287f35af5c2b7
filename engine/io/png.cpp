// PNG encoding into memory (io/png_encode.hpp), then an atomic replace of a regular file or a
// new path: write a temporary file in the same folder (same file system), rename it over the
// target. No fsync: the guarantee wanted is "never a half-written picture under the final name",
// not durability. "-" and names of our own descriptors (/dev/stdout, /dev/fd/N,
// /proc/self/fd/N) are written through the descriptor; any other existing file that is not a
// regular file (a device, a FIFO) is opened and written in place, as a rename would replace it.
#include "io/png.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <optional>
#include <string_view>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <string>
#include <system_error>
#include <vector>

#include "core/error.hpp"
#include "res/io.hpp"

#include "io/png_encode.hpp"

namespace crystals {
namespace {

std::string errnoText(int error) {
    return std::generic_category().message(error);
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& why) {
    throw Error("cannot write \"" + path.string() + "\": " + why);
}

std::filesystem::path folderOf(const std::filesystem::path& path) {
    const std::filesystem::path parent = path.parent_path();
    return parent.empty() ? std::filesystem::path(".") : parent;
}

// A name beside `path` that no other writer (thread or process) picks at the same time.
std::filesystem::path tempPathFor(const std::filesystem::path& path) {
    static std::atomic<unsigned> counter{0};
    // Appended piecewise: `"." + string` trips GCC 12's false -Wrestrict positive.
    std::string name = ".";
    name += path.filename().string();
    name += ".tmp-";
    name += std::to_string(::getpid());
    name += '-';
    name += std::to_string(counter++);
    return folderOf(path) / name;
}

// Writes all of `bytes` to `fd`. Returns 0 or the errno.
int writeAll(int fd, const std::vector<uint8_t>& bytes) {
    size_t done = 0;
    int error = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            error = n < 0 ? errno : EIO;
            break;
        }
        done += static_cast<size_t>(n);
    }
    return error;
}

// Creates `temp` exclusively and writes all of `bytes` to it. Returns 0 or the errno.
int writeFile(const std::filesystem::path& temp, const std::vector<uint8_t>& bytes) {
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) return errno;
    int error = writeAll(fd, bytes);
    // close() can report a deferred write error (NFS, quota): it counts as a failed write.
    if (::close(fd) != 0 && error == 0) error = errno;
    return error;
}

// "-" is standard output; the other names of a descriptor of ours are res's.
std::optional<int> namedDescriptor(std::string_view path) {
    if (path == "-") return STDOUT_FILENO;
    return res::namedDescriptor(path);
}

std::string labelOf(const std::filesystem::path& path) {
    return path == "-" ? std::string("standard output") : path.string();
}

// The descriptor must be open for writing and not a terminal (a PNG is binary).
void checkDescriptor(const std::filesystem::path& path, int fd) {
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags < 0) fail(labelOf(path), "descriptor " + std::to_string(fd) + " is not open");
    if ((flags & O_ACCMODE) == O_RDONLY)
        fail(labelOf(path), "descriptor " + std::to_string(fd) + " is open for reading only");
    if (::isatty(fd))
        fail(labelOf(path), "refusing to write a PNG to a terminal: redirect it to a file");
}

// An existing file that is not regular: a device or a FIFO, written in place. Opening a FIFO
// waits for its reader.
void writeInPlace(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) fail(path, errnoText(errno));
    if (::isatty(fd)) {
        ::close(fd);
        fail(path, "refusing to write a PNG to a terminal");
    }
    int error = writeAll(fd, bytes);
    if (::close(fd) != 0 && error == 0) error = errno;
    if (error != 0) fail(path, errnoText(error));
}

void replaceAtomically(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
    const std::filesystem::path temp = tempPathFor(path);
    if (const int error = writeFile(temp, bytes); error != 0) {
        ::unlink(temp.c_str());
        fail(path, errnoText(error));
    }
    if (::rename(temp.c_str(), path.c_str()) != 0) {
        const int error = errno;
        ::unlink(temp.c_str());
        fail(path, errnoText(error));
    }
}

void writeBytes(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
    if (const auto fd = namedDescriptor(path.string())) {
        checkDescriptor(path, *fd);
        if (const int error = writeAll(*fd, bytes); error != 0)
            fail(labelOf(path), errnoText(error));
        return;
    }
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        if (errno != ENOENT) fail(path, errnoText(errno));
        replaceAtomically(path, bytes);  // a new path (or a dangling link, replaced as today)
    } else if (S_ISREG(st.st_mode)) {
        replaceAtomically(path, bytes);  // a link to a regular file: the link is replaced
    } else if (S_ISDIR(st.st_mode)) {
        fail(path, "it is a folder");
    } else {
        writeInPlace(path, bytes);
    }
}

}  // namespace

void writePng(const std::filesystem::path& path, uint32_t width, uint32_t height,
              std::span<const uint8_t> rgba, bool bottomUp) {
    std::vector<uint8_t> encoded;
    try {
        encoded = encodePng(width, height, rgba, bottomUp);
    } catch (const Error& e) {
        fail(path, e.what());
    }
    writeBytes(path, encoded);
}

void checkWritable(const std::filesystem::path& path) {
    if (const auto fd = namedDescriptor(path.string())) return checkDescriptor(path, *fd);
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
        if (::access(path.c_str(), W_OK) != 0) fail(path, errnoText(errno));
        return;  // written in place: nothing is created beside it
    }
    const std::filesystem::path folder = folderOf(path);
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        fail(path, "folder \"" + folder.string() + "\" does not exist");
    if (std::filesystem::is_directory(path, ec)) fail(path, "it is a folder");
    const std::filesystem::path temp = tempPathFor(path);
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) fail(path, errnoText(errno));
    ::close(fd);
    ::unlink(temp.c_str());
}

}  // namespace crystals
