// RES v1 reader: every field is bounds-checked before use; errors name the archive, the entry
// index and the byte offset of the offending field.
#include "res/archive.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "bytes.hpp"
#include "res/crc32c.hpp"
#include "res/format.hpp"
#include "res/io.hpp"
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
    a.label_ = path.string();
    a.parse(check);
    return a;
}

Archive Archive::read(const std::filesystem::path& path, std::uint64_t maxBytes, Check check) {
    Archive a;
    a.copy_ = readRegularFile(path, maxBytes);
    a.bytes_ = a.copy_;
    a.label_ = path.string();
    a.parse(check);
    return a;
}

Archive Archive::view(std::span<const std::byte> bytes, std::string label, Check check) {
    Archive a;
    a.bytes_ = bytes;
    a.label_ = std::move(label);
    a.parse(check);
    return a;
}

void Archive::parse(Check check) {
    const std::byte* b = bytes_.data();
    const std::uint64_t size = bytes_.size();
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
        const EntryView view{e.name, bytes_.subspan(e.offset, e.size)};
        if (e.name == format::checksumEntryName) {
            checksumEntry_ = view;
            checksumTableIndex_ = i;
            continue;
        }
        userIndex[i] = static_cast<std::uint32_t>(entries_.size());
        entries_.push_back(view);
        tableIndex_.push_back(i);
    }
    sorted_.reserve(entries_.size());
    for (std::uint32_t i : byName)
        if (!checksumEntry_ || i != checksumTableIndex_) sorted_.push_back(userIndex[i]);

    if (checksumEntry_) {
        const std::span<const std::byte> d = checksumEntry_->data;
        const std::uint64_t at = raw[checksumTableIndex_].offset;
        auto recordError = [&](std::uint64_t rel, const std::string& what) {
            return entryError(checksumTableIndex_, at + rel,
                              std::string(format::checksumEntryName) + ": " + what);
        };
        if (d.size() < format::checksumHeaderSize)
            throw recordError(0, "truncated checksum record: expected at least 12 bytes, got " +
                                     std::to_string(d.size()));
        if (std::memcmp(d.data(), format::checksumMagic.data(), 3) != 0 ||
            std::uint8_t(d[3]) != format::checksumVersion)
            throw recordError(0, "bad checksum record magic: expected \"RCK\" 01");
        const std::uint32_t n = detail::load32be(d.data() + 4);
        if (n != entries_.size())
            throw recordError(4, "checksum record covers " + std::to_string(n) +
                                     " entries, the archive has " +
                                     std::to_string(entries_.size()) +
                                     " (rewritten by a tool unaware of checksums?)");
        if (d.size() != format::checksumHeaderSize + 4ull * n)
            throw recordError(0, "checksum record size " + std::to_string(d.size()) +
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

std::uint32_t Archive::byteOffset(std::size_t i) const {
    return static_cast<std::uint32_t>(entries_[i].data.data() - bytes_.data());
}

std::optional<std::uint32_t> Archive::recordedCrc(std::size_t i) const {
    if (crcs_.empty() || i >= crcs_.size()) return std::nullopt;
    return crcs_[i];
}

void Archive::verify() const {
    if (!checksumEntry_) return;
    std::vector<std::byte> buffer(mapping_ ? verifyChunk : 0);
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        std::uint32_t crc = 0;
        if (!buffer.empty()) {
            const std::uint64_t begin = byteOffset(i), size = entries_[i].data.size();
            for (std::uint64_t done = 0; done < size;) {
                const ssize_t n = ::pread(mapping_->fd(), buffer.data(),
                                          std::min<std::uint64_t>(buffer.size(), size - done),
                                          static_cast<off_t>(begin + done));
                if (n < 0 && errno == EINTR) continue;
                if (n <= 0)
                    throw Error(label_ + ": entry " + std::to_string(tableIndex_[i]) + ", byte " +
                                std::to_string(begin + done) + ": read failed");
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
    return mapping_ ? mapping_->fd() : -1;
}

}  // namespace res
