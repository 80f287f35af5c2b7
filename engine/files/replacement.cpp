#include "files/replacement.hpp"

#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>

#include "files/error.hpp"

namespace files {
namespace {

std::atomic<unsigned> temporaries{0};  // with the pid, a name no other writer picks now

// ".NAME.tmp-PID-N" beside `destination`.
std::filesystem::path temporaryName(const std::filesystem::path& destination) {
    std::string name = temporaryPrefix(destination);
    // appended piecewise: GCC 12 warns falsely on chained + (-Wrestrict)
    name.append(std::to_string(::getpid())).append("-").append(std::to_string(temporaries++));
    return destination.parent_path() / name;
}

// The open file `fd` is still the one named `name` in `folder`.
bool stillNamed(int fd, int folder, const std::filesystem::path& name) {
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) != 0) return true;  // nothing to compare: kept as made
    return ::fstatat(folder, name.c_str(), &named, AT_SYMLINK_NOFOLLOW) == 0 &&
           held.st_dev == named.st_dev && held.st_ino == named.st_ino;
}

}  // namespace

std::filesystem::path folderOf(const std::filesystem::path& path) {
    const std::filesystem::path parent = path.parent_path();
    return parent.empty() ? std::filesystem::path(".") : parent;
}

std::string temporaryPrefix(const std::filesystem::path& destination) {
    std::string prefix = ".";  // the name cut to 200 bytes: NAME_MAX is 255
    prefix.append(destination.filename().string(), 0, 200).append(".tmp-");
    return prefix;
}

bool Replacement::lockUnderItsName() {
    int result;
    while ((result = ::flock(fd_.get(), LOCK_EX)) != 0 && errno == EINTR) {
    }
    // A file system without locks: a sweep cannot lock it either, so it is never removed.
    if (result != 0) return true;
    return stillNamed(fd_.get(), folder_, temporary_);
}

Replacement::Replacement(const std::filesystem::path& destination, std::string label, int folder)
    : folder_(folder), destination_(destination), label_(std::move(label)) {
    for (int attempt = 1;; ++attempt) {
        temporary_ = temporaryName(destination_);
        const int fd = ::openat(folder_, temporary_.c_str(),
                                O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd >= 0) {
            fd_ = FileDescriptor(fd);
            if (lockUnderItsName()) return;
            // A sweep removed it between the openat and the lock: made again under a new name.
            fd_ = FileDescriptor();
            errno = EEXIST;
        }
        if (errno != EEXIST || attempt == 100)  // EEXIST: left by a process of the same pid
            fail(label_, "cannot create a temporary file in " + folderOf(label_).string(), errno);
    }
}

Replacement::~Replacement() {
    if (!committed_) ::unlinkat(folder_, temporary_.c_str(), 0);
}

void Replacement::commit() {
    // fsync first: without it a crash soon after the rename may leave an empty file under the
    // final name (the rename reaches the disk before the data).
    if (::fsync(fd_.get()) != 0) fail(label_, "fsync failed", errno);
    // The lock lives as long as any descriptor of the file: a duplicate holds it until the
    // name is gone, while the close is checked before the rename (NFS reports late errors there).
    const FileDescriptor lock(::dup(fd_.get()));
    fd_.close(label_);
    if (::renameat(folder_, temporary_.c_str(), folder_, destination_.c_str()) != 0)
        fail(label_, "cannot rename " + temporary_.string() + " over it", errno);
    committed_ = true;
}

}  // namespace files
