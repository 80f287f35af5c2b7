// Files watched for changes by polling their status (modification time, size, inode), meant to
// run once per frame: one stat() per file, no thread, no inotify descriptor to manage. A file
// replaced by a rename (as editors save) or rewritten in place counts as changed; a file that
// disappears counts once, and again when it comes back.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace crystals {

class FileWatch {
  public:
    // Starts watching `path` from its current state (no-op when already watched).
    void add(const std::string& path);
    bool empty() const { return files_.empty(); }
    // The watched paths whose status differs from the last poll (or add), in add order.
    std::vector<std::string> poll();

  private:
    struct Stamp {
        bool exists = false;
        int64_t mtimeNs = 0;
        int64_t size = 0;
        uint64_t inode = 0;
        bool operator==(const Stamp&) const = default;
    };
    static Stamp stampOf(const std::string& path);
    struct File {
        std::string path;
        Stamp stamp;
    };
    std::vector<File> files_;
};

}  // namespace crystals
