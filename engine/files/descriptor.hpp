// A file descriptor owned by one object: closed when it goes, or checked by close().
#pragma once

#include <string>

namespace files {

class FileDescriptor {
  public:
    FileDescriptor() = default;
    explicit FileDescriptor(int fd) : fd_(fd) {}
    FileDescriptor(FileDescriptor&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
    FileDescriptor& operator=(FileDescriptor&& o) noexcept;
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    ~FileDescriptor();

    int get() const { return fd_; }
    explicit operator bool() const { return fd_ >= 0; }
    // Checks close()'s result (a deferred write error: NFS, quota): "LABEL: close failed: ...".
    void close(const std::string& label);

  private:
    int fd_ = -1;
};

}  // namespace files
