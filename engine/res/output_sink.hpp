// Streaming output of archives and entries: buffered, checked writes and copies with CRC-32C.
// Failures throw res::Error naming the file. (Descriptors, reads and where an output goes are
// the files layer's.)
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace res {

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
// (files::Output's temporary), the copy is done in the kernel (copy_file_range) window by window
// and the CRC computed over the bytes just written, read back; otherwise through a 1 MiB buffer.
// Either way memory use is bounded by one window. Without `checksum` the result may be 0 (the
// kernel copy then skips the read-back).
std::uint32_t copyRange(int in, const std::string& inLabel, std::uint64_t offset,
                        std::uint64_t size, OutputSink& out, bool checksum = true);

}  // namespace res
