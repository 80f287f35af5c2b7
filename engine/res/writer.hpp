// RES v1 writer. Entries are collected first (files are only stat'ed, RES inputs only have
// their tables read), then write() streams the archive: header and table, then each entry's
// data copied in chunks on a 16-byte boundary, then the checksum record. Memory use does not
// grow with the data.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>

namespace res {

struct WriteOptions {
    bool replace = false;   // a name added twice keeps the last instead of failing
    bool checksums = true;  // add the reserved .res-checksums entry
};

class Writer {
  public:
    explicit Writer(WriteOptions options = {}) : options_(options) {}

    // `file`'s contents as entry `name`; messages name the file by `origin` (default: path).
    void addFile(std::string name, const std::filesystem::path& file, std::string origin = {});
    // Every user entry of a RES archive, under its own name (its checksums are recomputed).
    void addArchive(const std::filesystem::path& archive, std::string origin = {});
    // addArchive when `file` is a RES archive (it starts with "RES" 0x01), else addFile.
    void addInput(std::string name, const std::filesystem::path& file, std::string origin = {});
    // Bytes in memory, which must stay alive until write() returns.
    void addBytes(std::string name, std::span<const std::byte> data, std::string origin);

    static bool isArchive(const std::filesystem::path& file);

    std::size_t entryCount() const { return entries_.size(); }
    std::uint64_t archiveSize() const;  // throws res::Error past the 4 GiB of v1 offsets
    // Streams the archive to `fd`; `label` names the output in messages.
    void write(int fd, const std::string& label) const;

  private:
    struct Source {
        std::string origin;
        std::filesystem::path file;  // empty for memory sources
        std::uint64_t offset = 0;
        std::uint64_t size = 0;
        std::uint64_t fileSize = 0;  // of `file` when planned: checked again after copying
        std::span<const std::byte> memory;
        std::optional<std::uint32_t> crc;  // known from a merged archive: checked on copy
    };
    void add(std::string name, Source source);

    WriteOptions options_;
    std::map<std::string, Source, std::less<>> entries_;  // sorted bytewise
};

}  // namespace res
