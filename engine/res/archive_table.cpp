// The checks of Archive::parse, phase by phase: every field is bounds-checked before use.
#include "res/archive_table.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "res/bytes.hpp"
#include "res/crc32c.hpp"
#include "res/format.hpp"

namespace res::detail {

Error headerError(const ArchiveBytes& archive, std::uint64_t at, const std::string& what) {
    return Error(archive.label + ": header, byte " + std::to_string(at) + ": " + what);
}

Error entryError(const ArchiveBytes& archive, std::uint64_t index, std::uint64_t at,
                 const std::string& what) {
    return Error(archive.label + ": entry " + std::to_string(index) + ", byte " +
                 std::to_string(at) + ": " + what);
}

std::string hex32(std::uint32_t v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%08x", v);
    return buf;
}

std::uint32_t checkHeader(const ArchiveBytes& archive) {
    const std::byte* b = archive.bytes.data();
    const std::uint64_t size = archive.size;
    if (size < format::headerSize)
        throw headerError(archive, 0,
                          "truncated header: expected at least 8 bytes (\"RES\", version, "
                          "entry count), got " +
                              std::to_string(size));
    if (std::memcmp(b, format::magic.data(), 3) != 0) {
        char got[16];
        std::snprintf(got, sizeof got, "%02x %02x %02x", unsigned(b[0]), unsigned(b[1]),
                      unsigned(b[2]));
        throw headerError(archive, 0,
                          std::string("bad magic: expected \"RES\" (52 45 53), got ") + got);
    }
    if (std::uint8_t(b[3]) != format::version)
        throw headerError(archive, 3,
                          "unsupported version " + std::to_string(unsigned(b[3])) + ": expected 1");
    const std::uint32_t count = load32be(b + 4);
    // Each entry takes at least 13 bytes: the three fields and a one-byte name.
    const std::uint64_t maxCount = (size - format::headerSize) / (format::entryFixedSize + 1);
    if (count > maxCount)
        throw headerError(archive, 4,
                          "entry count " + std::to_string(count) +
                              " larger than the file can hold: " + std::to_string(size) +
                              " bytes hold at most " + std::to_string(maxCount) + " entries");
    return count;
}

EntryTable readEntryTable(const ArchiveBytes& archive, std::uint32_t count) {
    const std::byte* b = archive.bytes.data();
    const std::uint64_t size = archive.size;
    EntryTable table;
    table.entries.reserve(count);
    std::uint64_t pos = format::headerSize;
    for (std::uint32_t i = 0; i < count; ++i) {
        TableEntry e{};
        e.entryStart = pos;
        if (size - pos < 4)
            throw entryError(archive, i, pos,
                             "truncated entry table: the name length needs 4 bytes, " +
                                 std::to_string(size - pos) + " left");
        const std::uint32_t nameLength = load32be(b + pos);
        if (nameLength == 0)
            throw entryError(archive, i, pos, "empty name: expected a name length >= 1");
        if (nameLength > size - pos - 4)
            throw entryError(archive, i, pos,
                             "name length " + std::to_string(nameLength) +
                                 " runs past the end of the archive (" +
                                 std::to_string(size - pos - 4) + " bytes left)");
        pos += 4;
        e.name = {reinterpret_cast<const char*>(b + pos), nameLength};
        if (const auto nul = e.name.find('\0'); nul != std::string_view::npos)
            throw entryError(archive, i, pos + nul, "name holds a NUL byte: expected none");
        pos += nameLength;
        if (size - pos < 8)
            throw entryError(archive, i, pos,
                             "truncated entry table: the data size and offset need 8 bytes, " +
                                 std::to_string(size - pos) + " left");
        e.fieldsAt = pos;
        e.size = load32be(b + pos);
        e.offset = load32be(b + pos + 4);
        pos += 8;
        table.entries.push_back(e);
    }
    table.end = pos;
    return table;
}

void checkDataRanges(const ArchiveBytes& archive, const EntryTable& table) {
    for (std::uint32_t i = 0; i < table.entries.size(); ++i) {
        const TableEntry& e = table.entries[i];
        const std::uint64_t end = std::uint64_t(e.offset) + e.size;
        const std::string range =
            "data offset " + std::to_string(e.offset) + " size " + std::to_string(e.size);
        if (end > format::maxOffset)
            throw entryError(
                archive, i, e.fieldsAt,
                range + " overflows 32 bits (ends at byte " + std::to_string(end) + ")");
        if (end > archive.size)
            throw entryError(archive, i, e.fieldsAt,
                             range + " runs past the end of the archive (" +
                                 std::to_string(archive.size) + " bytes)");
        if (e.offset < table.end)
            throw entryError(archive, i, e.fieldsAt + 4,
                             range + " overlaps the entry table (which ends at byte " +
                                 std::to_string(table.end) + ")");
    }
}

std::vector<std::uint32_t> nameOrder(const ArchiveBytes& archive, const EntryTable& table) {
    const std::vector<TableEntry>& raw = table.entries;
    std::vector<std::uint32_t> byName(raw.size());
    for (std::uint32_t i = 0; i < raw.size(); ++i) byName[i] = i;
    std::sort(byName.begin(), byName.end(), [&](std::uint32_t l, std::uint32_t r) {
        return raw[l].name < raw[r].name || (raw[l].name == raw[r].name && l < r);
    });
    // Duplicates are refused: a lookup would be ambiguous.
    for (std::size_t k = 1; k < byName.size(); ++k) {
        const TableEntry& e = raw[byName[k]];
        if (e.name == raw[byName[k - 1]].name)
            throw entryError(archive, byName[k], e.entryStart,
                             "duplicate name " + quoted(e.name) + ": also entry " +
                                 std::to_string(byName[k - 1]));
    }
    return byName;
}

std::vector<std::uint32_t> checkChecksumRecord(const ArchiveBytes& archive,
                                               std::span<const std::byte> record,
                                               const ChecksumRecordPlace& place,
                                               std::size_t userEntries, std::uint64_t tableEnd) {
    auto recordError = [&](std::uint64_t rel, const std::string& what) {
        return entryError(archive, place.tableIndex, place.at + rel,
                          std::string(format::checksumEntryName) + ": " + what);
    };
    if (place.size < format::checksumHeaderSize)
        throw recordError(0, "truncated checksum record: expected at least 12 bytes, got " +
                                 std::to_string(place.size));
    const std::byte* d = record.data();
    if (std::memcmp(d, format::checksumMagic.data(), 3) != 0 ||
        std::uint8_t(d[3]) != format::checksumVersion)
        throw recordError(0, "bad checksum record magic: expected \"RCK\" 01");
    const std::uint32_t n = load32be(d + 4);
    if (n != userEntries)
        throw recordError(4, "checksum record covers " + std::to_string(n) +
                                 " entries, the archive has " + std::to_string(userEntries) +
                                 " (rewritten by a tool unaware of checksums?)");
    if (place.size != format::checksumHeaderSize + 4ull * n)
        throw recordError(0, "checksum record size " + std::to_string(place.size) + ": expected " +
                                 std::to_string(format::checksumHeaderSize + 4ull * n));
    const std::uint32_t recorded = load32be(d + 8);
    const std::uint32_t computed = crc32c(archive.bytes.first(tableEnd));
    if (recorded != computed)
        throw recordError(8, "entry table checksum mismatch: recorded " + hex32(recorded) +
                                 ", computed " + hex32(computed));
    std::vector<std::uint32_t> crcs(n);
    for (std::uint32_t k = 0; k < n; ++k)
        crcs[k] = load32be(d + format::checksumHeaderSize + 4 * k);
    return crcs;
}

}  // namespace res::detail
