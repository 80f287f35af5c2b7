// Checked archive output: buffered writes, chunked copies with CRC-32C.
#include "res/output_sink.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/errno_text.hpp"
#include "res/archive.hpp"
#include "res/bytes.hpp"
#include "res/crc32c.hpp"

namespace res {
namespace {
constexpr std::size_t bufferSize = 256 * 1024;
constexpr std::size_t copyChunk = 1024 * 1024;
constexpr std::size_t window = 4 * 1024 * 1024;  // per copy_file_range and CRC mapping
}  // namespace

OutputSink::OutputSink(int fd, std::string label)
    : fd_(fd), label_(std::move(label)), buffer_(bufferSize) {}

void OutputSink::writeAll(std::span<const std::byte> bytes) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            throw Error(label_ + ": write failed: " + crystals::errnoText(errno));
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
        if (n < 0) throw Error(label_ + ": cannot read back: " + crystals::errnoText(errno));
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
        if (position < 0) throw Error(label_ + ": cannot seek: " + crystals::errnoText(errno));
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
                            "): " + crystals::errnoText(errno));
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
                        crystals::errnoText(errno));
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

}  // namespace res
