#include "io/file_watch.hpp"

#include <sys/stat.h>

#include <algorithm>

namespace crystals {

FileWatch::Stamp FileWatch::stampOf(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return {};
    return {true, int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec, int64_t(st.st_size),
            uint64_t(st.st_ino)};
}

void FileWatch::add(const std::string& path) {
    if (std::any_of(files_.begin(), files_.end(), [&](const File& f) { return f.path == path; }))
        return;
    files_.push_back({path, stampOf(path)});
}

std::vector<std::string> FileWatch::poll() {
    std::vector<std::string> changed;
    for (File& f : files_) {
        const Stamp now = stampOf(f.path);
        if (now == f.stamp) continue;
        f.stamp = now;
        changed.push_back(f.path);
    }
    return changed;
}

}  // namespace crystals
