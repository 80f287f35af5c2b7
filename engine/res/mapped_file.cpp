// mmap of a whole file, read-only and private.
#include "res/mapped_file.hpp"

#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <utility>

#include "core/errno_text.hpp"
#include "files/read.hpp"
#include "res/archive.hpp"
#include "res/bytes.hpp"

namespace res {

MappedFile::MappedFile(const std::filesystem::path& path) {
    fd_ = files::openForReading(path);
    const files::FileDescriptor& fd = fd_;
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0)
        throw Error(path.string() + ": cannot stat: " + crystals::errnoText(errno));
    if (!S_ISREG(st.st_mode)) throw Error(files::notRegularFile(path, st.st_mode));
    size_ = static_cast<std::size_t>(st.st_size);
    if (size_ == 0) return;  // mmap refuses length 0
    void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd.get(), 0);
    if (p == MAP_FAILED) throw Error(path.string() + ": cannot map: " + crystals::errnoText(errno));
    data_ = static_cast<const std::byte*>(p);
}

MappedFile::MappedFile(MappedFile&& other) noexcept
    : fd_(std::move(other.fd_)),
      data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)) {}

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
    if (this != &other) {
        if (data_) ::munmap(const_cast<std::byte*>(data_), size_);
        fd_ = std::move(other.fd_);
        data_ = std::exchange(other.data_, nullptr);
        size_ = std::exchange(other.size_, 0);
    }
    return *this;
}

MappedFile::~MappedFile() {
    if (data_) ::munmap(const_cast<std::byte*>(data_), size_);
}

}  // namespace res
