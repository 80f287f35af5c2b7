// RES v1 writer: deterministic layout (names sorted bytewise, no time stamps), each entry's
// data on a 16-byte boundary, streamed copies, CRC-32C record written last (computed by a
// second thread while the data is copied).
#include "res/writer.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <vector>

#include "core/errno_text.hpp"
#include "files/read.hpp"
#include "res/archive.hpp"
#include "res/bytes.hpp"
#include "res/checksummer.hpp"
#include "res/crc32c.hpp"
#include "res/entry_name.hpp"
#include "res/format.hpp"
#include "res/output_sink.hpp"

namespace res {
namespace {

using files::FileDescriptor;
using files::notRegularFile;
using files::openForReading;

struct Layout {
    std::vector<std::uint64_t> offsets;  // per user entry, in name order
    std::uint64_t tableEnd = 0;
    std::uint64_t checksumOffset = 0;
    std::uint64_t checksumSize = 0;
    std::uint64_t total = 0;
};

}  // namespace

void Writer::add(std::string name, Source source) {
    if (name.empty()) throw Error(source.origin + ": empty entry name");
    if (name.find('\0') != std::string::npos)
        throw Error(source.origin + ": entry name " + detail::quoted(name) + " holds a NUL byte");
    if (name.size() > format::maxOffset)
        throw Error(source.origin + ": entry name longer than 4 GiB");
    if (const std::string problem = entryNameProblem(name); !problem.empty())
        throw Error(source.origin + ": the entry name " + detail::quoted(name) + " is " + problem +
                    ", which no archive holds (resgen unpack could not write it under a folder)");
    if (name == format::checksumEntryName)
        throw Error(source.origin + ": the entry name " + detail::quoted(name) +
                    " is reserved for checksums");
    if (source.size > format::maxOffset)
        throw Error(source.origin + ": " + std::to_string(source.size) +
                    " bytes: larger than the 4 GiB a RES v1 entry can hold");
    auto it = entries_.find(name);
    if (it != entries_.end()) {
        if (!options_.replace)
            throw Error("duplicate entry name " + detail::quoted(name) + ": from " +
                        it->second.origin + " and from " + source.origin +
                        " (--replace keeps the last)");
        it->second = std::move(source);
        return;
    }
    entries_.emplace(std::move(name), std::move(source));
}

void Writer::addFile(std::string name, const std::filesystem::path& file, std::string origin) {
    if (origin.empty()) origin = file.string();
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0)
        throw Error(origin + ": cannot stat: " + crystals::errnoText(errno));
    if (!S_ISREG(st.st_mode)) throw Error(notRegularFile(origin, st.st_mode));
    Source s;
    s.origin = std::move(origin);
    s.file = file;
    s.size = static_cast<std::uint64_t>(st.st_size);
    s.fileSize = s.size;
    add(std::move(name), std::move(s));
}

void Writer::addArchive(const std::filesystem::path& archive, std::string origin) {
    if (origin.empty()) origin = archive.string();
    // Only the table is read (and its checksum checked); the data is checked while copied.
    const Archive a = Archive::openTable(archive, maxTableBytes, Archive::Check::structure);
    for (std::size_t i = 0; i < a.entries().size(); ++i) {
        const EntryView& e = a.entries()[i];
        Source s;
        s.origin = origin + " (entry " + std::to_string(a.tableIndex(i)) + ")";
        s.file = archive;
        s.offset = a.byteOffset(i);
        s.size = a.dataSize(i);
        s.fileSize = a.fileSize();
        s.crc = a.recordedCrc(i);
        add(std::string(e.name), std::move(s));
    }
}

bool Writer::isArchive(const std::filesystem::path& file) {
    FileDescriptor fd = openForReading(file);
    char head[4];
    const ssize_t n = ::pread(fd.get(), head, 4, 0);
    return n == 4 && std::memcmp(head, format::magic.data(), 3) == 0 &&
           std::uint8_t(head[3]) == format::version;
}

void Writer::addInput(std::string name, const std::filesystem::path& file, std::string origin) {
    struct stat st {};
    if (::stat(file.c_str(), &st) == 0 && S_ISREG(st.st_mode) && isArchive(file))
        addArchive(file, std::move(origin));
    else
        addFile(std::move(name), file, std::move(origin));
}

void Writer::addBytes(std::string name, std::span<const std::byte> data, std::string origin) {
    Source s;
    s.origin = std::move(origin);
    s.size = data.size();
    s.memory = data;
    add(std::move(name), std::move(s));
}

static Layout plan(const std::map<std::string, std::uint64_t, std::less<>>& sizes, bool checksums) {
    Layout l;
    l.tableEnd = format::headerSize;
    for (const auto& [name, size] : sizes) l.tableEnd += format::entryFixedSize + name.size();
    if (checksums) l.tableEnd += format::entryFixedSize + format::checksumEntryName.size();
    std::uint64_t pos = detail::alignUp(l.tableEnd, format::dataAlignment);
    for (const auto& [name, size] : sizes) {
        const std::uint64_t at = detail::alignUp(pos, format::dataAlignment);
        l.offsets.push_back(at);
        pos = at + size;
    }
    if (checksums) {
        l.checksumOffset = detail::alignUp(pos, format::dataAlignment);
        l.checksumSize = format::checksumHeaderSize + 4 * sizes.size();
        pos = l.checksumOffset + l.checksumSize;
    }
    l.total = pos;
    return l;
}

std::uint64_t Writer::archiveSize() const {
    std::map<std::string, std::uint64_t, std::less<>> sizes;
    for (const auto& [name, s] : entries_) sizes.emplace(name, s.size);
    const Layout l = plan(sizes, options_.checksums);
    if (l.total > format::maxOffset)
        throw Error("the archive would take " + std::to_string(l.total) +
                    " bytes: RES v1 offsets stop at 4 GiB");
    return l.total;
}

// Header and table: small, built in memory. The reserved entry sits at its sorted place.
static std::vector<std::byte> tableBytes(const auto& entries, const Layout& l, bool checksums) {
    const std::uint32_t count = static_cast<std::uint32_t>(entries.size() + (checksums ? 1 : 0));
    std::vector<std::byte> table(l.tableEnd);
    std::memcpy(table.data(), format::magic.data(), 3);
    table[3] = std::byte(format::version);
    detail::store32be(table.data() + 4, count);
    std::size_t p = format::headerSize;
    auto putEntry = [&](std::string_view name, std::uint64_t size, std::uint64_t offset) {
        detail::store32be(table.data() + p, static_cast<std::uint32_t>(name.size()));
        std::memcpy(table.data() + p + 4, name.data(), name.size());
        p += 4 + name.size();
        detail::store32be(table.data() + p, static_cast<std::uint32_t>(size));
        detail::store32be(table.data() + p + 4, static_cast<std::uint32_t>(offset));
        p += 8;
    };
    bool reservedPut = !checksums;
    std::size_t k = 0;
    for (const auto& [name, s] : entries) {
        if (!reservedPut && std::string_view(name) > format::checksumEntryName) {
            putEntry(format::checksumEntryName, l.checksumSize, l.checksumOffset);
            reservedPut = true;
        }
        putEntry(name, s.size, l.offsets[k++]);
    }
    if (!reservedPut) putEntry(format::checksumEntryName, l.checksumSize, l.checksumOffset);
    return table;
}

// Every entry's bytes at its offset; returns the CRC-32C of the entries held in memory (those
// of files come from the Checksummer, which reads them beside this copy).
static std::vector<std::uint32_t> copyEntries(const auto& entries, const Layout& l,
                                              OutputSink& out) {
    std::vector<std::uint32_t> memoryCrcs;
    std::size_t k = 0;
    for (const auto& [name, s] : entries) {
        out.zeros(static_cast<std::size_t>(l.offsets[k++] - out.written()));
        if (s.file.empty()) {
            memoryCrcs.push_back(crc32c(s.memory));
            out.write(s.memory);
            continue;
        }
        FileDescriptor in = openForReading(s.file);
        ::posix_fadvise(in.get(), 0, 0, POSIX_FADV_SEQUENTIAL);  // a hint only
        copyRange(in.get(), s.origin, s.offset, s.size, out, /*checksum=*/false);
        struct stat st {};
        if (::fstat(in.get(), &st) != 0 || static_cast<std::uint64_t>(st.st_size) != s.fileSize)
            throw Error(s.origin + ": changed size while being packed");
    }
    return memoryCrcs;
}

void Writer::write(int fd, const std::string& label) const {
    archiveSize();  // refuses archives past 4 GiB before anything is written
    std::map<std::string, std::uint64_t, std::less<>> sizes;
    for (const auto& [name, s] : entries_) sizes.emplace(name, s.size);
    const Layout l = plan(sizes, options_.checksums);
    const std::vector<std::byte> table = tableBytes(entries_, l, options_.checksums);

    OutputSink out(fd, label);
    out.write(table);
    std::vector<std::byte> record(l.checksumSize);
    if (options_.checksums) {
        std::memcpy(record.data(), format::checksumMagic.data(), 3);
        record[3] = std::byte(format::checksumVersion);
        detail::store32be(record.data() + 4, static_cast<std::uint32_t>(entries_.size()));
        detail::store32be(record.data() + 8, crc32c(table));
    }

    // Checksums are needed for the record, and to check entries merged from archives.
    std::vector<detail::Checksummer::Job> jobs;
    for (const auto& [name, s] : entries_)
        if (!s.file.empty() && (options_.checksums || s.crc))
            jobs.push_back({s.file, s.origin, s.offset, s.size});
    detail::Checksummer checksummer(std::move(jobs));
    const std::vector<std::uint32_t> memoryCrcs = copyEntries(entries_, l, out);

    const std::vector<std::uint32_t> fileCrcs = checksummer.results();
    std::size_t nextFile = 0, nextMemory = 0, k = 0;
    for (const auto& [name, s] : entries_) {
        std::uint32_t crc = 0;
        if (s.file.empty()) {
            crc = memoryCrcs[nextMemory++];
        } else if (options_.checksums || s.crc) {
            crc = fileCrcs[nextFile++];
            if (s.crc && *s.crc != crc)
                throw Error(s.origin + ": checksum mismatch in the input archive: entry " +
                            detail::quoted(name) + " is corrupt");
        }
        if (options_.checksums)
            detail::store32be(record.data() + format::checksumHeaderSize + 4 * k, crc);
        ++k;
    }
    if (options_.checksums) {
        out.zeros(static_cast<std::size_t>(l.checksumOffset - out.written()));
        out.write(record);
    }
    out.flush();
}

}  // namespace res
