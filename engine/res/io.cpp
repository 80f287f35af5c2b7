// Checked descriptor I/O: buffered output, chunked copies with CRC-32C, atomic replacement.
#include "res/io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>

#include "res/bytes.hpp"
#include "res/archive.hpp"
#include "res/crc32c.hpp"

namespace res {
namespace {
constexpr std::size_t bufferSize = 256 * 1024;
constexpr std::size_t copyChunk = 1024 * 1024;
constexpr std::size_t window = 4 * 1024 * 1024;  // per copy_file_range and CRC mapping
}  // namespace

FileDescriptor& FileDescriptor::operator=(FileDescriptor&& o) noexcept {
    if (this != &o) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = o.fd_;
        o.fd_ = -1;
    }
    return *this;
}

FileDescriptor::~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
}

void FileDescriptor::close(const std::string& label) {
    const int fd = fd_;
    fd_ = -1;
    if (fd >= 0 && ::close(fd) != 0)
        throw Error(label + ": close failed: " + detail::errnoText(errno));
}

FileDescriptor openForReading(const std::filesystem::path& path) {
    // O_NONBLOCK: opening a FIFO with no writer would wait for one; the caller's fstat then
    // refuses it. Reads of regular files ignore the flag; it is cleared all the same.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) throw Error(path.string() + ": cannot open: " + detail::errnoText(errno));
    FileDescriptor owned(fd);
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0)
        throw Error(path.string() + ": cannot set blocking mode: " + detail::errnoText(errno));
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
    if (::fstat(fd.get(), &st) != 0)
        throw Error(path.string() + ": cannot stat: " + detail::errnoText(errno));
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
        if (n < 0)
            throw Error(path.string() + ": read failed at byte " + std::to_string(done) + ": " +
                        detail::errnoText(errno));
        if (n == 0)
            throw Error(path.string() + ": file ended at byte " + std::to_string(done) + " of " +
                        std::to_string(size) + " (did it change while read?)");
        done += static_cast<std::size_t>(n);
    }
    return bytes;
}

OutputSink::OutputSink(int fd, std::string label)
    : fd_(fd), label_(std::move(label)), buffer_(bufferSize) {}

void OutputSink::writeAll(std::span<const std::byte> bytes) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            throw Error(label_ + ": write failed: " + detail::errnoText(errno));
        }
        if (n == 0) throw Error(label_ + ": write failed: no progress");
        bytes = bytes.subspan(static_cast<std::size_t>(n));
    }
}

void OutputSink::write(std::span<const std::byte> bytes) {
    if (bytes.empty()) return;  // may be a null span: memcpy must not see it
    written_ += bytes.size();
    if (used_ + bytes.size() <= buffer_.size()) {
        std::memcpy(buffer_.data() + used_, bytes.data(), bytes.size());
        used_ += bytes.size();
        return;
    }
    flush();
    if (bytes.size() >= buffer_.size()) {
        writeAll(bytes);
    } else {
        std::memcpy(buffer_.data(), bytes.data(), bytes.size());
        used_ = bytes.size();
    }
}

void OutputSink::zeros(std::size_t count) {
    static constexpr std::byte zero[64] = {};
    while (count > 0) {
        const std::size_t n = count < sizeof zero ? count : sizeof zero;
        write({zero, n});
        count -= n;
    }
}

void OutputSink::flush() {
    writeAll({buffer_.data(), used_});
    used_ = 0;
}

std::uint32_t copyRange(int in, const std::string& inLabel, std::uint64_t offset,
                        std::uint64_t size, OutputSink& out, bool checksum) {
    return out.copyFrom(in, inLabel, offset, size, checksum);
}

bool OutputSink::kernelCopyUsable() {
    if (kernelCopy_ < 0) {
        struct stat st {};
        const int flags = ::fcntl(fd_, F_GETFL);
        kernelCopy_ = flags >= 0 && (flags & O_ACCMODE) == O_RDWR && !(flags & O_APPEND) &&
                      ::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode);
    }
    return kernelCopy_ == 1;
}

std::uint32_t OutputSink::crcOfWritten(std::uint64_t position, std::size_t size,
                                       std::uint32_t crc) {
    // Read back from the page cache: checksums what the archive holds. (Mapping the output
    // back measured slower: faults on freshly dirtied pages.)
    if (readBack_.empty()) readBack_.resize(copyChunk);
    for (std::size_t done = 0; done < size;) {
        const ssize_t n = ::pread(fd_, readBack_.data(), std::min(readBack_.size(), size - done),
                                  static_cast<off_t>(position + done));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw Error(label_ + ": cannot read back: " + detail::errnoText(errno));
        if (n == 0) throw Error(label_ + ": cannot read back: the file is shorter");
        crc = crc32c({readBack_.data(), static_cast<std::size_t>(n)}, crc);
        done += static_cast<std::size_t>(n);
    }
    return crc;
}

std::uint32_t OutputSink::copyFrom(int in, const std::string& inLabel, std::uint64_t offset,
                                   std::uint64_t size, bool checksum) {
    flush();
    std::uint32_t crc = 0;
    while (size > 0 && kernelCopyUsable()) {
        const off_t position = ::lseek(fd_, 0, SEEK_CUR);
        if (position < 0) throw Error(label_ + ": cannot seek: " + detail::errnoText(errno));
        const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(size, window));
        std::size_t done = 0;
        while (done < want) {
            auto from = static_cast<loff_t>(offset + done);
            const ssize_t n = ::copy_file_range(in, &from, fd_, nullptr, want - done, 0);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0 && done == 0 &&
                (errno == EXDEV || errno == EINVAL || errno == ENOSYS || errno == EOPNOTSUPP ||
                 errno == EBADF)) {
                kernelCopy_ = 0;  // not between these files: copy through the buffer
                break;
            }
            if (n < 0)
                throw Error(label_ + ": write failed (copying " + inLabel +
                            "): " + detail::errnoText(errno));
            if (n == 0)
                throw Error(inLabel + ": file ended at byte " + std::to_string(offset + done) +
                            ", " + std::to_string(size - done) +
                            " bytes short (did it change while packing?)");
            done += static_cast<std::size_t>(n);
        }
        if (kernelCopy_ == 0) break;
        if (checksum) crc = crcOfWritten(static_cast<std::uint64_t>(position), want, crc);
        written_ += want;
        offset += want;
        size -= want;
    }
    return size == 0 ? crc : copyThroughBuffer(in, inLabel, offset, size, crc);
}

std::uint32_t OutputSink::copyThroughBuffer(int in, const std::string& inLabel,
                                            std::uint64_t offset, std::uint64_t size,
                                            std::uint32_t crc) {
    if (readBack_.empty()) readBack_.resize(copyChunk);
    std::span<std::byte> chunk(readBack_);
    while (size > 0) {
        const std::size_t want =
            size < chunk.size() ? static_cast<std::size_t>(size) : chunk.size();
        const ssize_t n = ::pread(in, chunk.data(), want, static_cast<off_t>(offset));
        if (n < 0) {
            if (errno == EINTR) continue;
            throw Error(inLabel + ": read failed at byte " + std::to_string(offset) + ": " +
                        detail::errnoText(errno));
        }
        if (n == 0)
            throw Error(inLabel + ": file ended at byte " + std::to_string(offset) + ", " +
                        std::to_string(size) + " bytes short (did it change while packing?)");
        const std::span<const std::byte> got(chunk.data(), static_cast<std::size_t>(n));
        crc = crc32c(got, crc);
        write(got);
        offset += static_cast<std::uint64_t>(n);
        size -= static_cast<std::uint64_t>(n);
    }
    return crc;
}

AtomicOutput::AtomicOutput(std::filesystem::path destination)
    : destination_(std::move(destination)) {
    // Renaming over a device, FIFO or link would replace it with a regular file.
    struct stat st {};
    if (::lstat(destination_.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
        throw Error(destination_.string() +
                    ": not a regular file: refusing to replace it with one (write it in place)");
    std::filesystem::path dir = destination_.parent_path();
    if (dir.empty()) dir = ".";
    std::string base = ".";  // appended piecewise: GCC 12 warns falsely on chained + (-Wrestrict)
    base.append(destination_.filename().string()).append(".tmp-XXXXXX");
    std::string pattern = (dir / base).string();
    const int fd = ::mkostemp(pattern.data(), O_CLOEXEC);
    if (fd < 0)
        throw Error(destination_.string() + ": cannot create a temporary file in " + dir.string() +
                    ": " + detail::errnoText(errno));
    fd_ = FileDescriptor(fd);
    temporary_ = pattern;
    // mkstemp makes 0600; give the usual 0666 less the umask.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    if (::fchmod(fd, 0666 & ~mask) != 0) {
        ::unlink(temporary_.c_str());
        throw Error(temporary_.string() + ": cannot set permissions: " + detail::errnoText(errno));
    }
}

AtomicOutput::~AtomicOutput() {
    if (!committed_) ::unlink(temporary_.c_str());
}

void AtomicOutput::commit() {
    fd_.close(temporary_.string());
    if (::rename(temporary_.c_str(), destination_.c_str()) != 0)
        throw Error(destination_.string() + ": cannot rename " + temporary_.string() +
                    " over it: " + detail::errnoText(errno));
    committed_ = true;
}

std::optional<int> namedDescriptor(std::string_view path) {
    if (path == "/dev/stdout") return STDOUT_FILENO;
    if (path == "/dev/stderr") return STDERR_FILENO;
    for (const std::string_view prefix : {"/dev/fd/", "/proc/self/fd/"}) {
        if (!path.starts_with(prefix)) continue;
        const std::string_view digits = path.substr(prefix.size());
        int fd = -1;
        const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), fd);
        if (ec == std::errc() && end == digits.data() + digits.size() && !digits.empty()) return fd;
    }
    return std::nullopt;
}

}  // namespace res
