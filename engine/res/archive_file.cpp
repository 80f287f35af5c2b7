// What the reader reads through the file's descriptor rather than a mapping: openTable()'s
// table, and the entries' data that verify() checks.
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include "core/errno_text.hpp"
#include "res/archive.hpp"
#include "res/archive_table.hpp"
#include "res/bytes.hpp"
#include "res/crc32c.hpp"
#include "res/format.hpp"

namespace res {
namespace {

constexpr std::size_t verifyChunk = 4 * 1024 * 1024;

}  // namespace

namespace detail {

void readAt(int fd, const std::string& label, std::byte* out, std::uint64_t from,
            std::uint64_t count, std::uint64_t fileSize) {
    for (std::uint64_t done = 0; done < count;) {
        const ssize_t n = ::pread(fd, out + done, count - done, static_cast<off_t>(from + done));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0)
            throw Error(label + ": read failed at byte " + std::to_string(from + done) + ": " +
                        crystals::errnoText(errno));
        if (n == 0)
            throw Error(label + ": file ended at byte " + std::to_string(from + done) + " of " +
                        std::to_string(fileSize) + " (did it change while read?)");
        done += static_cast<std::uint64_t>(n);
    }
}

std::vector<std::byte> readTable(int fd, const std::string& label, std::uint64_t size,
                                 std::uint64_t limit) {
    std::vector<std::byte> table;
    const auto need = [&](std::uint64_t bytes) {
        if (bytes <= table.size()) return;
        if (bytes > limit)
            throw Error(label + ": the entry table takes more than " + std::to_string(limit) +
                        " bytes, beyond the limit");
        const std::uint64_t old = table.size();
        table.resize(std::min({std::max<std::uint64_t>(bytes, 2 * old), size, limit}));
        readAt(fd, label, table.data() + old, old, table.size() - old, size);
    };
    need(std::min<std::uint64_t>(size, 64 * 1024));
    if (table.size() < format::headerSize) return table;
    const std::uint32_t count = load32be(table.data() + 4);
    std::uint64_t pos = format::headerSize;
    for (std::uint32_t i = 0; i < count && pos + 4 <= size; ++i) {
        need(pos + 4);
        const std::uint64_t next = pos + 4 + load32be(table.data() + pos) + 8;
        if (next > size) break;
        need(next);
        pos = next;
    }
    return table;
}

}  // namespace detail

void Archive::verify() const {
    if (!checksumEntry_) return;
    std::vector<std::byte> buffer(fd() >= 0 ? verifyChunk : 0);
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        std::uint32_t crc = 0;
        if (!buffer.empty()) {
            const std::uint64_t begin = byteOffset(i), size = dataSize(i);
            for (std::uint64_t done = 0; done < size;) {
                const ssize_t n = ::pread(fd(), buffer.data(),
                                          std::min<std::uint64_t>(buffer.size(), size - done),
                                          static_cast<off_t>(begin + done));
                if (n < 0 && errno == EINTR) continue;
                if (n <= 0)
                    throw Error(label_ + ": entry " + std::to_string(tableIndex(i)) + ", byte " +
                                std::to_string(begin + done) +
                                (n == 0 ? ": file ended (did it change while read?)"
                                        : ": read failed: " + crystals::errnoText(errno)));
                crc = crc32c({buffer.data(), static_cast<std::size_t>(n)}, crc);
                done += static_cast<std::uint64_t>(n);
            }
        } else {
            crc = crc32c(entries_[i].data);
        }
        if (crc != crcs_[i])
            throw Error(label_ + ": entry " + std::to_string(tableIndex(i)) + " " +
                        detail::quoted(entries_[i].name) + ", byte " +
                        std::to_string(byteOffset(i)) + ": checksum mismatch: recorded " +
                        detail::hex32(crcs_[i]) + ", computed " + detail::hex32(crc));
    }
}

}  // namespace res
