// Opening an archive to read it; chunked entry copy with checksum check.
#include "entry_copy.hpp"

#include <algorithm>
#include <filesystem>

#include "res/crc32c.hpp"
#include "res/output_sink.hpp"

namespace resgen {

res::Archive openArchive(std::string_view path) {
    return res::Archive::openTable(std::filesystem::path(path), res::maxTableBytes,
                                   res::Archive::Check::structure);
}

void copyEntry(const res::Archive& archive, std::size_t index, int fd, const std::string& label) {
    const res::EntryView& e = archive.entries()[index];
    res::OutputSink out(fd, label);
    std::uint32_t crc = 0;
    if (archive.fd() >= 0) {
        // A file: copied through its descriptor (in the kernel where possible), so memory stays
        // flat and a file truncated underneath is a read error.
        crc = out.copyFrom(archive.fd(), archive.label(), archive.byteOffset(index),
                           archive.dataSize(index));
    } else {
        constexpr std::size_t chunk = 4 * 1024 * 1024;
        for (std::span<const std::byte> rest = e.data; !rest.empty();) {
            const auto part = rest.first(std::min(rest.size(), chunk));
            crc = res::crc32c(part, crc);
            out.write(part);
            rest = rest.subspan(part.size());
        }
    }
    out.flush();
    if (const auto recorded = archive.recordedCrc(index); recorded && *recorded != crc)
        throw res::Error(archive.label() + ": entry " + std::to_string(archive.tableIndex(index)) +
                         ", byte " + std::to_string(archive.byteOffset(index)) +
                         ": checksum mismatch: the data of \"" + std::string(e.name) +
                         "\" is corrupt");
}

}  // namespace resgen
