// The phases of Archive::parse, in the order it runs them, and the file reads of openTable():
// each phase checks its part of the archive and throws res::Error naming the archive, the entry
// index and the byte offset of the offending field.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "res/archive.hpp"

namespace res::detail {

// The archive a phase reads: its label for messages, its bytes (openTable(): the table only,
// whenever the file holds it) and the size of the whole archive, which bounds every field.
struct ArchiveBytes {
    const std::string& label;
    std::span<const std::byte> bytes;
    std::uint64_t size;
};

// One row of the entry table, as read.
struct TableEntry {
    std::string_view name;
    std::uint64_t entryStart;  // byte offset of the name length field
    std::uint64_t fieldsAt;    // byte offset of the data size field
    std::uint32_t size;
    std::uint32_t offset;
};

struct EntryTable {
    std::vector<TableEntry> entries;  // table order
    std::uint64_t end = 0;            // the byte after the table
};

Error headerError(const ArchiveBytes& archive, std::uint64_t at, const std::string& what);
Error entryError(const ArchiveBytes& archive, std::uint64_t index, std::uint64_t at,
                 const std::string& what);
std::string hex32(std::uint32_t v);  // "0000beef"

// 1. Magic, version and an entry count the file can hold; returns the count.
std::uint32_t checkHeader(const ArchiveBytes& archive);
// 2. Each entry's name and fields, within the file.
EntryTable readEntryTable(const ArchiveBytes& archive, std::uint32_t count);
// 3. Each entry's data within 32 bits, the file, and after the table.
void checkDataRanges(const ArchiveBytes& archive, const EntryTable& table);
// 4. The table indexes sorted by name (ties by index); refuses duplicate names.
std::vector<std::uint32_t> nameOrder(const ArchiveBytes& archive, const EntryTable& table);
// 5. The checksum record `record` (of `recordSize` bytes at `recordAt`, entry `tableIndex`) for
// `userEntries` entries, and the table's own checksum; returns the entries' recorded CRCs.
struct ChecksumRecordPlace {
    std::uint64_t at, size;
    std::uint32_t tableIndex;
};
std::vector<std::uint32_t> checkChecksumRecord(const ArchiveBytes& archive,
                                               std::span<const std::byte> record,
                                               const ChecksumRecordPlace& place,
                                               std::size_t userEntries, std::uint64_t tableEnd);

// Reads `count` bytes of `fd` from byte `from` into `out` (pread; `fileSize` for messages).
void readAt(int fd, const std::string& label, std::byte* out, std::uint64_t from,
            std::uint64_t count, std::uint64_t fileSize);
// The header and the entry table of a `size`-byte archive: read in growing pieces until every
// entry's fields are in, or up to the end of the file (the phases then name what is missing).
std::vector<std::byte> readTable(int fd, const std::string& label, std::uint64_t size,
                                 std::uint64_t limit);

}  // namespace res::detail
