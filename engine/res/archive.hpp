// Reader for RES version 1 archives: a mapped file, a file read into memory (whole, or its table
// only) or caller memory, checked field by field, handing out views into those bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/error.hpp"
#include "core/non_copyable.hpp"

namespace files {
class FileDescriptor;
}

namespace res {

// Every failure of the library: the message names the archive (or file), and for archive
// contents the entry index and byte offset. The engine's one error type, which the files
// layer's failures (reads, outputs) also are: a handler of res::Error catches those too.
using Error = crystals::Error;

struct EntryView {
    std::string_view name;
    std::span<const std::byte> data;
};

class MappedFile;
namespace detail {
struct ArchiveBytes;
struct EntryTable;
}  // namespace detail

// The largest entry table (with the header) openTable() reads into memory.
inline constexpr std::uint64_t maxTableBytes = 16ull << 20;

class Archive
    : crystals::NonCopyable {  // move-only; read-only views into a mapping or into caller memory
  public:
    // What open() and view() check before returning. The structure (every field, every bound)
    // is always checked, and so is the table checksum when the archive has one; `full` also
    // checks every entry's data checksum (what verify() does), reading all the data once.
    enum class Check { structure, full };

    static Archive open(const std::filesystem::path& path, Check check = Check::full);  // mmap
    static Archive view(std::span<const std::byte> bytes, std::string label,
                        Check check = Check::full);  // no copy: `bytes` must outlive the Archive
    // The file copied into memory, then checked as by open(): what the archive hands out stays
    // valid when the file is truncated or replaced while in use (a mapping would fault, SIGBUS).
    // Files that are not regular or larger than `maxBytes` are refused (res::Error).
    static Archive read(const std::filesystem::path& path, std::uint64_t maxBytes,
                        Check check = Check::full);
    // Only the header, the entry table (at most `tableLimit` bytes) and the checksum record are
    // read into memory (pread); the entries' data stays in the file and is read through fd()
    // (copies, verify()), so a file truncated underneath gives a read error, never SIGBUS, and
    // memory stays flat however large the archive. entries()[i].data is empty for such an
    // archive: dataSize(i) is the entry's size. Files that are not regular are refused.
    static Archive openTable(const std::filesystem::path& path,
                             std::uint64_t tableLimit = maxTableBytes, Check check = Check::full);

    Archive(Archive&&) noexcept;
    Archive& operator=(Archive&&) noexcept;
    ~Archive();

    std::span<const EntryView> entries() const { return entries_; }  // user entries, table order
    const EntryView* find(std::string_view name) const;              // nullptr if absent
    const std::string& label() const { return label_; }              // the path or the label
    std::span<const std::byte> bytes() const { return bytes_; }      // openTable(): the table only
    std::uint64_t fileSize() const { return fileSize_; }             // the whole archive's size

    // Index in the archive's entry table of entries()[i] (differs once the reserved checksum
    // entry sorts before it); used in messages.
    std::uint32_t tableIndex(std::size_t i) const { return places_[i].tableIndex; }
    std::uint32_t byteOffset(std::size_t i) const { return places_[i].offset; }  // of entries()[i]
    std::uint32_t dataSize(std::size_t i) const { return places_[i].size; }      // of entries()[i]

    bool hasChecksums() const { return checksumEntry_.has_value(); }
    // The CRC-32C recorded for entries()[i], when the archive carries checksums.
    std::optional<std::uint32_t> recordedCrc(std::size_t i) const;

    // Checks every entry's data against its recorded CRC-32C; throws res::Error naming the
    // first entry that fails. Does nothing for archives without checksums (2014 archives).
    // A mapped archive is read through its descriptor (pread, 4 MiB chunks) rather than the
    // mapping: measured 4x faster than faulting the mapping in, and memory stays flat.
    void verify() const;

    // The file's descriptor, for streaming copies and reads of large entries (that should not
    // fault a mapping in, or that openTable() left in the file); -1 for view() and read().
    int fd() const;

  private:
    Archive() = default;
    // The checks of archive_table.hpp in turn, then the entries and checksums taken from them.
    void parse(Check check);
    void takeEntries(const detail::EntryTable& table, const std::vector<std::uint32_t>& byName);
    void takeChecksums(const detail::ArchiveBytes& archive, const detail::EntryTable& table);

    struct Place {  // of a user entry, by entries() index
        std::uint32_t tableIndex, offset, size;
    };

    // What bytes_ lies in: one kind per way of opening.
    struct Borrowed {};  // view(): the caller's memory
    struct Mapped {      // open()
        std::unique_ptr<MappedFile> file;
    };
    struct Copied {  // read()
        std::vector<std::byte> bytes;
    };
    struct TableOnly {  // openTable(): the data stays in the file
        std::unique_ptr<files::FileDescriptor> file;
        std::vector<std::byte> table, checksumRecord;
    };
    std::variant<Borrowed, Mapped, Copied, TableOnly> storage_;
    std::span<const std::byte> bytes_;  // openTable(): the table only
    std::uint64_t fileSize_ = 0;
    std::string label_;
    std::vector<EntryView> entries_;
    std::vector<Place> places_;          // one per user entry
    std::vector<std::uint32_t> sorted_;  // indexes into entries_, by name
    std::optional<EntryView> checksumEntry_;
    std::uint32_t checksumTableIndex_ = 0;
    std::vector<std::uint32_t> crcs_;  // one per user entry, when present
};

}  // namespace res
