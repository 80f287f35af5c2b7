// RES v1 reader: every field is bounds-checked before use; errors name the archive, the entry
// index and the byte offset of the offending field.
#include "res/archive.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>

#include "files/read.hpp"
#include "res/bytes.hpp"
#include "res/crc32c.hpp"
#include "res/format.hpp"
#include "res/mapped_file.hpp"

namespace res {
namespace {

constexpr std::size_t verifyChunk = 4 * 1024 * 1024;

std::string hex32(std::uint32_t v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%08x", v);
    return buf;
}

struct RawEntry {
    std::string_view name;
    std::uint64_t entryStart;  // byte offset of the name length field
    std::uint64_t fieldsAt;    // byte offset of the data size field
    std::uint32_t size;
    std::uint32_t offset;
};

}  // namespace

Archive::Archive(Archive&&) noexcept = default;
Archive& Archive::operator=(Archive&&) noexcept = default;
Archive::~Archive() = default;

Archive Archive::open(const std::filesystem::path& path, Check check) {
    Archive a;
    a.mapping_ = std::make_unique<MappedFile>(path);
    a.bytes_ = a.mapping_->bytes();
    a.fileSize_ = a.bytes_.size();
    a.label_ = path.string();
    a.parse(check);
    return a;
}

Archive Archive::read(const std::filesystem::path& path, std::uint64_t maxBytes, Check check) {
    Archive a;
    a.copy_ = files::readRegularFile(path, maxBytes);
    a.bytes_ = a.copy_;
    a.fileSize_ = a.bytes_.size();
    a.label_ = path.string();
    a.parse(check);
    return a;
}

namespace {

// Reads `count` bytes of `fd` from byte `from` into `out`.
void readAt(int fd, const std::string& label, std::byte* out, std::uint64_t from,
            std::uint64_t count, std::uint64_t fileSize) {
    for (std::uint64_t done = 0; done < count;) {
        const ssize_t n = ::pread(fd, out + done, count - done, static_cast<off_t>(from + done));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0)
            throw Error(label + ": read failed at byte " + std::to_string(from + done) + ": " +
                        detail::errnoText(errno));
        if (n == 0)
            throw Error(label + ": file ended at byte " + std::to_string(from + done) + " of " +
                        std::to_string(fileSize) + " (did it change while read?)");
        done += static_cast<std::uint64_t>(n);
    }
}

// The header and the entry table of a `size`-byte archive: read in growing pieces until every
// entry's fields are in, or up to the end of the file (parse() then names what is missing).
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
    const std::uint32_t count = detail::load32be(table.data() + 4);
    std::uint64_t pos = format::headerSize;
    for (std::uint32_t i = 0; i < count && pos + 4 <= size; ++i) {
        need(pos + 4);
        const std::uint64_t next = pos + 4 + detail::load32be(table.data() + pos) + 8;
        if (next > size) break;
        need(next);
        pos = next;
    }
    return table;
}

}  // namespace

Archive Archive::openTable(const std::filesystem::path& path, std::uint64_t tableLimit,
                           Check check) {
    Archive a;
    std::uint64_t size = 0;
    a.file_ = std::make_unique<files::FileDescriptor>(
        files::openRegularFile(path, std::numeric_limits<std::uint64_t>::max(), size));
    a.label_ = path.string();
    a.fileSize_ = size;
    a.copy_ = readTable(a.file_->get(), a.label_, size, tableLimit);
    a.bytes_ = a.copy_;
    a.parse(check);
    return a;
}

Archive Archive::view(std::span<const std::byte> bytes, std::string label, Check check) {
    Archive a;
    a.bytes_ = bytes;
    a.fileSize_ = bytes.size();
    a.label_ = std::move(label);
    a.parse(check);
    return a;
}

void Archive::parse(Check check) {
    // openTable(): bytes_ holds the table whenever the file does (readTable); the bounds below
    // are the file's.
    const std::byte* b = bytes_.data();
    const std::uint64_t size = fileSize_;
    const bool tableOnly = file_ != nullptr;
    auto headerError = [&](std::uint64_t at, const std::string& what) {
        return Error(label_ + ": header, byte " + std::to_string(at) + ": " + what);
    };
    auto entryError = [&](std::uint64_t index, std::uint64_t at, const std::string& what) {
        return Error(label_ + ": entry " + std::to_string(index) + ", byte " + std::to_string(at) +
                     ": " + what);
    };

    if (size < format::headerSize)
        throw headerError(0,
                          "truncated header: expected at least 8 bytes (\"RES\", version, "
                          "entry count), got " +
                              std::to_string(size));
    if (std::memcmp(b, format::magic.data(), 3) != 0) {
        char got[16];
        std::snprintf(got, sizeof got, "%02x %02x %02x", unsigned(b[0]), unsigned(b[1]),
                      unsigned(b[2]));
        throw headerError(0, std::string("bad magic: expected \"RES\" (52 45 53), got ") + got);
    }
    if (std::uint8_t(b[3]) != format::version)
        throw headerError(3,
                          "unsupported version " + std::to_string(unsigned(b[3])) + ": expected 1");
    const std::uint32_t count = detail::load32be(b + 4);
    // Each entry takes at least 13 bytes: the three fields and a one-byte name.
    const std::uint64_t maxCount = (size - format::headerSize) / (format::entryFixedSize + 1);
    if (count > maxCount)
        throw headerError(4, "entry count " + std::to_string(count) +
                                 " larger than the file can hold: " + std::to_string(size) +
                                 " bytes hold at most " + std::to_string(maxCount) + " entries");

    std::vector<RawEntry> raw;
    raw.reserve(count);
    std::uint64_t pos = format::headerSize;
    for (std::uint32_t i = 0; i < count; ++i) {
        RawEntry e{};
        e.entryStart = pos;
        if (size - pos < 4)
            throw entryError(i, pos,
                             "truncated entry table: the name length needs 4 bytes, " +
                                 std::to_string(size - pos) + " left");
        const std::uint32_t nameLength = detail::load32be(b + pos);
        if (nameLength == 0) throw entryError(i, pos, "empty name: expected a name length >= 1");
        if (nameLength > size - pos - 4)
            throw entryError(i, pos,
                             "name length " + std::to_string(nameLength) +
                                 " runs past the end of the archive (" +
                                 std::to_string(size - pos - 4) + " bytes left)");
        pos += 4;
        e.name = {reinterpret_cast<const char*>(b + pos), nameLength};
        if (const auto nul = e.name.find('\0'); nul != std::string_view::npos)
            throw entryError(i, pos + nul, "name holds a NUL byte: expected none");
        pos += nameLength;
        if (size - pos < 8)
            throw entryError(i, pos,
                             "truncated entry table: the data size and offset need 8 "
                             "bytes, " +
                                 std::to_string(size - pos) + " left");
        e.fieldsAt = pos;
        e.size = detail::load32be(b + pos);
        e.offset = detail::load32be(b + pos + 4);
        pos += 8;
        raw.push_back(e);
    }
    const std::uint64_t tableEnd = pos;

    for (std::uint32_t i = 0; i < count; ++i) {
        const RawEntry& e = raw[i];
        const std::uint64_t end = std::uint64_t(e.offset) + e.size;
        const std::string range =
            "data offset " + std::to_string(e.offset) + " size " + std::to_string(e.size);
        if (end > format::maxOffset)
            throw entryError(
                i, e.fieldsAt,
                range + " overflows 32 bits (ends at byte " + std::to_string(end) + ")");
        if (end > size)
            throw entryError(
                i, e.fieldsAt,
                range + " runs past the end of the archive (" + std::to_string(size) + " bytes)");
        if (e.offset < tableEnd)
            throw entryError(i, e.fieldsAt + 4,
                             range +
                                 " overlaps the entry table (which ends "
                                 "at byte " +
                                 std::to_string(tableEnd) + ")");
    }

    // Name index, for find() and to refuse duplicates (a lookup would be ambiguous).
    std::vector<std::uint32_t> byName(count);
    for (std::uint32_t i = 0; i < count; ++i) byName[i] = i;
    std::sort(byName.begin(), byName.end(), [&](std::uint32_t l, std::uint32_t r) {
        return raw[l].name < raw[r].name || (raw[l].name == raw[r].name && l < r);
    });
    for (std::size_t k = 1; k < byName.size(); ++k) {
        const RawEntry& e = raw[byName[k]];
        if (e.name == raw[byName[k - 1]].name)
            throw entryError(byName[k], e.entryStart,
                             "duplicate name " + detail::quoted(e.name) + ": also entry " +
                                 std::to_string(byName[k - 1]));
    }

    entries_.reserve(count);
    std::vector<std::uint32_t> userIndex(count, 0);
    for (std::uint32_t i = 0; i < count; ++i) {
        const RawEntry& e = raw[i];
        const EntryView view{
            e.name, tableOnly ? std::span<const std::byte>() : bytes_.subspan(e.offset, e.size)};
        if (e.name == format::checksumEntryName) {
            checksumEntry_ = view;
            checksumTableIndex_ = i;
            continue;
        }
        userIndex[i] = static_cast<std::uint32_t>(entries_.size());
        entries_.push_back(view);
        tableIndex_.push_back(i);
        offsets_.push_back(e.offset);
        sizes_.push_back(e.size);
    }
    sorted_.reserve(entries_.size());
    for (std::uint32_t i : byName)
        if (!checksumEntry_ || i != checksumTableIndex_) sorted_.push_back(userIndex[i]);

    if (checksumEntry_) {
        const std::uint64_t at = raw[checksumTableIndex_].offset;
        const std::uint64_t recordSize = raw[checksumTableIndex_].size;
        if (tableOnly) {  // as much as a valid record for this table holds
            const std::uint64_t most = format::checksumHeaderSize + 4ull * entries_.size();
            checksumRecord_.resize(std::min(recordSize, most));
            readAt(file_->get(), label_, checksumRecord_.data(), at, checksumRecord_.size(), size);
        }
        const std::span<const std::byte> d =
            tableOnly ? std::span<const std::byte>(checksumRecord_) : checksumEntry_->data;
        auto recordError = [&](std::uint64_t rel, const std::string& what) {
            return entryError(checksumTableIndex_, at + rel,
                              std::string(format::checksumEntryName) + ": " + what);
        };
        if (recordSize < format::checksumHeaderSize)
            throw recordError(0, "truncated checksum record: expected at least 12 bytes, got " +
                                     std::to_string(recordSize));
        if (std::memcmp(d.data(), format::checksumMagic.data(), 3) != 0 ||
            std::uint8_t(d[3]) != format::checksumVersion)
            throw recordError(0, "bad checksum record magic: expected \"RCK\" 01");
        const std::uint32_t n = detail::load32be(d.data() + 4);
        if (n != entries_.size())
            throw recordError(4, "checksum record covers " + std::to_string(n) +
                                     " entries, the archive has " +
                                     std::to_string(entries_.size()) +
                                     " (rewritten by a tool unaware of checksums?)");
        if (recordSize != format::checksumHeaderSize + 4ull * n)
            throw recordError(0, "checksum record size " + std::to_string(recordSize) +
                                     ": expected " +
                                     std::to_string(format::checksumHeaderSize + 4ull * n));
        const std::uint32_t recorded = detail::load32be(d.data() + 8);
        const std::uint32_t computed = crc32c(bytes_.first(tableEnd));
        if (recorded != computed)
            throw recordError(8, "entry table checksum mismatch: recorded " + hex32(recorded) +
                                     ", computed " + hex32(computed));
        crcs_.resize(n);
        for (std::uint32_t k = 0; k < n; ++k)
            crcs_[k] = detail::load32be(d.data() + format::checksumHeaderSize + 4 * k);
    }
    if (check == Check::full) verify();
}

const EntryView* Archive::find(std::string_view name) const {
    auto it =
        std::lower_bound(sorted_.begin(), sorted_.end(), name,
                         [&](std::uint32_t i, std::string_view n) { return entries_[i].name < n; });
    if (it == sorted_.end() || entries_[*it].name != name) return nullptr;
    return &entries_[*it];
}

std::optional<std::uint32_t> Archive::recordedCrc(std::size_t i) const {
    if (crcs_.empty() || i >= crcs_.size()) return std::nullopt;
    return crcs_[i];
}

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
                    throw Error(label_ + ": entry " + std::to_string(tableIndex_[i]) + ", byte " +
                                std::to_string(begin + done) +
                                (n == 0 ? ": file ended (did it change while read?)"
                                        : ": read failed: " + detail::errnoText(errno)));
                crc = crc32c({buffer.data(), static_cast<std::size_t>(n)}, crc);
                done += static_cast<std::uint64_t>(n);
            }
        } else {
            crc = crc32c(entries_[i].data);
        }
        if (crc != crcs_[i])
            throw Error(label_ + ": entry " + std::to_string(tableIndex_[i]) + " " +
                        detail::quoted(entries_[i].name) + ", byte " +
                        std::to_string(byteOffset(i)) + ": checksum mismatch: recorded " +
                        hex32(crcs_[i]) + ", computed " + hex32(crc));
    }
}

int Archive::fd() const {
    return mapping_ ? mapping_->fd() : file_ ? file_->get() : -1;
}

}  // namespace res
