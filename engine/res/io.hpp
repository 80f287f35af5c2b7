// File descriptors (RAII) and streaming I/O used by the writer and the tool: every read and
// write is checked, and failures throw res::Error naming the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace res {

class FileDescriptor {
  public:
    FileDescriptor() = default;
    explicit FileDescriptor(int fd) : fd_(fd) {}
    FileDescriptor(FileDescriptor&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
    FileDescriptor& operator=(FileDescriptor&& o) noexcept;
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    ~FileDescriptor();

    int get() const { return fd_; }
    explicit operator bool() const { return fd_ >= 0; }
    void close(const std::string& label);  // checks close()'s result

  private:
    int fd_ = -1;
};

// Never blocks (a FIFO without a writer opens at once); throws res::Error.
FileDescriptor openForReading(const std::filesystem::path& path);

// "PATH: not a regular file (a FIFO); expected a regular file", for a stat's st_mode.
std::string notRegularFile(const std::filesystem::path& path, unsigned mode);

// A regular file opened for reading, its size in `size`: anything else (a directory, a FIFO,
// a device such as /dev/zero) and a file of more than `maxBytes` are refused with a res::Error
// naming the file, the kind or the limit.
FileDescriptor openRegularFile(const std::filesystem::path& path, std::uint64_t maxBytes,
                               std::uint64_t& size);
// The whole of such a file, copied: what is read cannot change when the file does.
std::vector<std::byte> readRegularFile(const std::filesystem::path& path, std::uint64_t maxBytes);

// "/dev/stdout", "/dev/stderr", "/dev/fd/N" and "/proc/self/fd/N" name a descriptor of ours,
// which an output must write through: opening the name anew would lose its offset and O_APPEND
// (`3>>log`) and fails for sockets; renaming over it would replace the file the shell opened.
std::optional<int> namedDescriptor(std::string_view path);

// Buffered, checked writes to a descriptor; large writes bypass the buffer.
class OutputSink {
  public:
    OutputSink(int fd, std::string label);
    void write(std::span<const std::byte> bytes);
    void zeros(std::size_t count);
    void flush();
    // Appends `size` bytes of `in` from `offset`, returning their CRC-32C (see copyRange).
    std::uint32_t copyFrom(int in, const std::string& inLabel, std::uint64_t offset,
                           std::uint64_t size, bool checksum = true);
    std::uint64_t written() const { return written_; }
    const std::string& label() const { return label_; }

  private:
    void writeAll(std::span<const std::byte> bytes);
    bool kernelCopyUsable();
    std::uint32_t crcOfWritten(std::uint64_t position, std::size_t size, std::uint32_t crc);
    std::uint32_t copyThroughBuffer(int in, const std::string& inLabel, std::uint64_t offset,
                                    std::uint64_t size, std::uint32_t crc);
    int fd_;
    int kernelCopy_ = -1;              // unknown, 0 no, 1 yes
    std::vector<std::byte> readBack_;  // copy and read-back chunk, allocated on first use
    std::string label_;
    std::vector<std::byte> buffer_;
    std::size_t used_ = 0;
    std::uint64_t written_ = 0;
};

// Copies `size` bytes of `in` from `offset` to `out`, returning their CRC-32C; fails, naming
// `inLabel`, if the file ends early. When `out` is a regular file open for reading and writing
// (AtomicOutput's), the copy is done in the kernel (copy_file_range) window by window and the
// CRC computed over the bytes just written, read back; otherwise through a 1 MiB buffer.
// Either way memory use is bounded by one window. Without `checksum` the result may be 0 (the
// kernel copy then skips the read-back).
std::uint32_t copyRange(int in, const std::string& inLabel, std::uint64_t offset,
                        std::uint64_t size, OutputSink& out, bool checksum = true);

// A file written under a temporary name in the destination's folder, renamed over the
// destination by commit(); removed if never committed, leaving any old file untouched. The
// destination must be new or a regular file: anything else (a device, a FIFO, a symbolic
// link) is refused, since the rename would replace it.
class AtomicOutput {
  public:
    explicit AtomicOutput(std::filesystem::path destination);
    AtomicOutput(const AtomicOutput&) = delete;
    AtomicOutput& operator=(const AtomicOutput&) = delete;
    ~AtomicOutput();
    int fd() const { return fd_.get(); }
    const std::filesystem::path& temporary() const { return temporary_; }
    void commit();

  private:
    std::filesystem::path destination_;
    std::filesystem::path temporary_;
    FileDescriptor fd_;
    bool committed_ = false;
};

}  // namespace res
