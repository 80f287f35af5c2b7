// A whole file mapped read-only (RAII): the mapping and the descriptor (kept for streaming
// reads) are released by the destructor. An empty file maps to an empty span.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>

#include "core/non_copyable.hpp"
#include "files/descriptor.hpp"

namespace res {

class MappedFile : crystals::NonCopyable {
  public:
    explicit MappedFile(const std::filesystem::path& path);  // throws res::Error
    MappedFile(MappedFile&& other) noexcept;
    MappedFile& operator=(MappedFile&& other) noexcept;
    ~MappedFile();

    std::span<const std::byte> bytes() const { return {data_, size_}; }
    int fd() const { return fd_.get(); }  // for pread/copy_file_range of large ranges

  private:
    files::FileDescriptor fd_;
    const std::byte* data_ = nullptr;
    std::size_t size_ = 0;
};

}  // namespace res
