#include "files/replacement.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>

#include "files/error.hpp"

namespace files {
namespace {

std::atomic<unsigned> temporaries{0};  // with the pid, a name no other writer picks now

// ".NAME.tmp-PID-N" beside `destination` (the name cut to 200 bytes: NAME_MAX is 255).
std::filesystem::path temporaryName(const std::filesystem::path& destination) {
    std::string name = ".";  // appended piecewise: GCC 12 warns falsely on chained + (-Wrestrict)
    name.append(destination.filename().string(), 0, 200).append(".tmp-");
    name.append(std::to_string(::getpid())).append("-").append(std::to_string(temporaries++));
    return destination.parent_path() / name;
}

std::string folderOf(const std::string& label) {
    const std::filesystem::path parent = std::filesystem::path(label).parent_path();
    return parent.empty() ? std::string(".") : parent.string();
}

}  // namespace

Replacement::Replacement(const std::filesystem::path& destination, std::string label, int folder)
    : folder_(folder), destination_(destination), label_(std::move(label)) {
    for (int attempt = 1;; ++attempt) {
        temporary_ = temporaryName(destination_);
        const int fd = ::openat(folder_, temporary_.c_str(),
                                O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd >= 0) {
            fd_ = FileDescriptor(fd);
            return;
        }
        if (errno != EEXIST || attempt == 100)  // EEXIST: left by a process of the same pid
            fail(label_, "cannot create a temporary file in " + folderOf(label_), errno);
    }
}

Replacement::~Replacement() {
    if (!committed_) ::unlinkat(folder_, temporary_.c_str(), 0);
}

void Replacement::commit() {
    // fsync first: without it a crash soon after the rename may leave an empty file under the
    // final name (the rename reaches the disk before the data).
    if (::fsync(fd_.get()) != 0) fail(label_, "fsync failed", errno);
    fd_.close(label_);
    if (::renameat(folder_, temporary_.c_str(), folder_, destination_.c_str()) != 0)
        fail(label_, "cannot rename " + temporary_.string() + " over it", errno);
    committed_ = true;
}

}  // namespace files
