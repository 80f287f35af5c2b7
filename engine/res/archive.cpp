// RES v1 reader: the ways an archive is opened, and its parse as named phases (their checks in
// archive_table.cpp, the reads through the descriptor in archive_file.cpp).
#include "res/archive.hpp"

#include <algorithm>
#include <limits>

#include "files/read.hpp"
#include "res/archive_table.hpp"
#include "res/bytes.hpp"
#include "res/crc32c.hpp"
#include "res/format.hpp"
#include "res/mapped_file.hpp"

namespace res {

Archive::Archive(Archive&&) noexcept = default;
Archive& Archive::operator=(Archive&&) noexcept = default;
Archive::~Archive() = default;

Archive Archive::open(const std::filesystem::path& path, Check check) {
    Archive a;
    a.bytes_ = a.storage_.emplace<Mapped>(Mapped{std::make_unique<MappedFile>(path)}).file->bytes();
    a.fileSize_ = a.bytes_.size();
    a.label_ = path.string();
    a.parse(check);
    return a;
}

Archive Archive::read(const std::filesystem::path& path, std::uint64_t maxBytes, Check check) {
    Archive a;
    a.bytes_ = a.storage_.emplace<Copied>(Copied{files::readRegularFile(path, maxBytes)}).bytes;
    a.fileSize_ = a.bytes_.size();
    a.label_ = path.string();
    a.parse(check);
    return a;
}

Archive Archive::openTable(const std::filesystem::path& path, std::uint64_t tableLimit,
                           Check check) {
    Archive a;
    std::uint64_t size = 0;
    TableOnly& stored =
        a.storage_.emplace<TableOnly>(TableOnly{std::make_unique<files::FileDescriptor>(
            files::openRegularFile(path, std::numeric_limits<std::uint64_t>::max(), size))});
    a.label_ = path.string();
    a.fileSize_ = size;
    stored.table = detail::readTable(stored.file->get(), a.label_, size, tableLimit);
    a.bytes_ = stored.table;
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
    // openTable(): bytes_ holds the table whenever the file does (readTable); the bounds are the
    // file's.
    const detail::ArchiveBytes archive{label_, bytes_, fileSize_};
    const std::uint32_t count = detail::checkHeader(archive);
    const detail::EntryTable table = detail::readEntryTable(archive, count);
    detail::checkDataRanges(archive, table);
    takeEntries(table, detail::nameOrder(archive, table));
    if (checksumEntry_) takeChecksums(archive, table);
    if (check == Check::full) verify();
}

// The user entries in table order, their places and name order; the checksum entry apart.
void Archive::takeEntries(const detail::EntryTable& table,
                          const std::vector<std::uint32_t>& byName) {
    const bool tableOnly = std::holds_alternative<TableOnly>(storage_);
    const std::uint32_t count = static_cast<std::uint32_t>(table.entries.size());
    entries_.reserve(count);
    std::vector<std::uint32_t> userIndex(count, 0);
    for (std::uint32_t i = 0; i < count; ++i) {
        const detail::TableEntry& e = table.entries[i];
        const EntryView view{
            e.name, tableOnly ? std::span<const std::byte>() : bytes_.subspan(e.offset, e.size)};
        if (e.name == format::checksumEntryName) {
            checksumEntry_ = view;
            checksumTableIndex_ = i;
            continue;
        }
        userIndex[i] = static_cast<std::uint32_t>(entries_.size());
        entries_.push_back(view);
        places_.push_back({i, e.offset, e.size});
    }
    sorted_.reserve(entries_.size());
    for (std::uint32_t i : byName)
        if (!checksumEntry_ || i != checksumTableIndex_) sorted_.push_back(userIndex[i]);
}

// The checksum record (openTable(): read from the file, as much as a valid one holds), checked.
void Archive::takeChecksums(const detail::ArchiveBytes& archive, const detail::EntryTable& table) {
    const detail::TableEntry& entry = table.entries[checksumTableIndex_];
    const detail::ChecksumRecordPlace place{entry.offset, entry.size, checksumTableIndex_};
    std::span<const std::byte> record = checksumEntry_->data;
    if (auto* stored = std::get_if<TableOnly>(&storage_)) {
        const std::uint64_t most = format::checksumHeaderSize + 4ull * entries_.size();
        stored->checksumRecord.resize(std::min(place.size, most));
        detail::readAt(stored->file->get(), label_, stored->checksumRecord.data(), place.at,
                       stored->checksumRecord.size(), fileSize_);
        record = stored->checksumRecord;
    }
    crcs_ = detail::checkChecksumRecord(archive, record, place, entries_.size(), table.end);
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

int Archive::fd() const {
    if (const auto* mapped = std::get_if<Mapped>(&storage_)) return mapped->file->fd();
    if (const auto* stored = std::get_if<TableOnly>(&storage_)) return stored->file->get();
    return -1;
}

}  // namespace res
