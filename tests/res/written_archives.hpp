// Archives the writer tests (writer_test, checksums_test) make: three entries, written to a file
// through one of the writer's two copy paths, and the big-endian fields of the bytes.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <vector>

#include "res/writer.hpp"
#include "support.hpp"

namespace restest {

// O_WRONLY: the writer copies through its buffer; O_RDWR: in the kernel (copy_file_range),
// checksummed by mapping the output back.
inline std::vector<std::byte> writeToFile(const res::Writer& w, const std::filesystem::path& path,
                                          int access = O_WRONLY) {
    const int fd = ::open(path.c_str(), access | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) throw std::runtime_error("open");
    w.write(fd, path.string());
    ::close(fd);
    return restest::readFile(path);
}
inline std::uint32_t get32(std::span<const std::byte> b, std::size_t at) {
    return std::uint32_t(b[at]) << 24 | std::uint32_t(b[at + 1]) << 16 |
           std::uint32_t(b[at + 2]) << 8 | std::uint32_t(b[at + 3]);
}
inline void put32(std::vector<std::byte>& v, std::size_t at, std::uint32_t x) {
    for (int i = 0; i < 4; ++i) v[at + i] = std::byte(x >> (24 - 8 * i));
}
inline res::Writer threeEntries(res::WriteOptions o) {
    static const auto hi = bytesOf("hi"), xyz = bytesOf("xyz");
    res::Writer w(o);
    w.addBytes("z", xyz, "z");  // any order in, sorted out
    w.addBytes("b/c", {}, "b/c");
    w.addBytes("a", hi, "a");
    return w;
}

}  // namespace restest
