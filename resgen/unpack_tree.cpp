// Opening an unpack target's folders without following links, and replacing its files.
#include "unpack_tree.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/errno_text.hpp"
#include "files/replacement.hpp"
#include "res/archive.hpp"

namespace resgen {
namespace {

// `name`'s components before the last; "" and "." ones (as in "a//b", "./a") are skipped, as
// the file system would. Names with ".." were refused earlier.
std::vector<std::string> foldersOf(std::string_view name) {
    std::vector<std::string> parts;
    for (std::size_t begin = 0;;) {
        const std::size_t end = name.find('/', begin);
        if (end == std::string_view::npos) break;
        const std::string_view part = name.substr(begin, end - begin);
        if (!part.empty() && part != ".") parts.emplace_back(part);
        begin = end + 1;
    }
    return parts;
}

std::string leafOf(std::string_view name) {
    const std::size_t slash = name.rfind('/');
    return std::string(slash == std::string_view::npos ? name : name.substr(slash + 1));
}

}  // namespace

UnpackTree::UnpackTree(std::filesystem::path root, bool create)
    : root_(std::move(root)), create_(create) {
    if (create_) {
        std::error_code ec;
        std::filesystem::create_directories(root_, ec);
        if (ec) throw res::Error(root_.string() + ": cannot create the folder: " + ec.message());
    }
    // The root is the caller's choice: a link there is followed.
    const int fd = ::open(root_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0 && (create_ || errno != ENOENT))
        throw res::Error(root_.string() +
                         ": cannot open the folder: " + crystals::errnoText(errno));
    rootFd_ = files::FileDescriptor(fd);
}

files::FileDescriptor UnpackTree::openFolder(int parent, const std::string& component,
                                             const std::filesystem::path& path) {
    for (int attempt = 0; attempt < 10; ++attempt) {
        const int fd =
            ::openat(parent, component.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (fd >= 0) return files::FileDescriptor(fd);
        const int err = errno;
        if (err == ENOENT) {
            if (!create_) return {};
            if (::mkdirat(parent, component.c_str(), 0777) != 0 && errno != EEXIST)
                throw res::Error(path.string() +
                                 ": cannot create the folder: " + crystals::errnoText(errno));
            continue;  // made (or made by someone else): open it
        }
        struct stat st {};
        if (::fstatat(parent, component.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0) {
            if (S_ISLNK(st.st_mode))
                throw res::Error(path.string() +
                                 ": a symbolic link: unpack follows no links below its folder");
            if (!S_ISDIR(st.st_mode))
                throw res::Error(path.string() + ": exists and is not a folder");
        }
        throw res::Error(path.string() + ": cannot open the folder: " + crystals::errnoText(err));
    }
    throw res::Error(path.string() + ": cannot create the folder: it keeps disappearing");
}

int UnpackTree::folderOf(std::string_view name) {
    if (!rootFd_) return -1;
    const std::vector<std::string> parts = foldersOf(name);
    std::size_t keep = 0;
    while (keep < chain_.size() && keep < parts.size() && chain_[keep].first == parts[keep]) ++keep;
    chain_.erase(chain_.begin() + static_cast<std::ptrdiff_t>(keep), chain_.end());
    std::filesystem::path path = root_;
    for (std::size_t i = 0; i < keep; ++i) path /= parts[i];
    int fd = keep > 0 ? chain_.back().second.get() : rootFd_.get();
    for (std::size_t i = keep; i < parts.size(); ++i) {
        path /= parts[i];
        files::FileDescriptor next = openFolder(fd, parts[i], path);
        if (!next) return -1;
        fd = next.get();
        chain_.emplace_back(parts[i], std::move(next));
    }
    return fd;
}

void UnpackTree::check(std::string_view name) {
    const int folder = folderOf(name);
    if (folder < 0) return;  // made when written
    struct stat st {};
    if (::fstatat(folder, leafOf(name).c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 &&
        S_ISDIR(st.st_mode))
        throw res::Error((root_ / name).string() + ": a folder: cannot replace it with a file");
}

void UnpackTree::write(std::string_view name,
                       const std::function<void(int fd, const std::string& label)>& fill) {
    const int folder = folderOf(name);
    const std::string leaf = leafOf(name);
    const std::string label = (root_ / name).string();
    // Beside the file (openat in its folder, O_EXCL | O_NOFOLLOW), so the rename stays on its
    // file system and replaces whatever is at the name, a link included.
    files::Replacement file(leaf, label, folder);
    fill(file.fd(), label);
    file.commit();
}

}  // namespace resgen
