// A file written under a temporary name beside its destination and renamed over it by
// commit(), so that the destination holds its old contents or all of the new ones, never a
// part. The temporary is created exclusively (O_EXCL, never through a link), open for reading
// and writing, with the usual 0666 less the umask; it is removed unless commit() succeeded.
// While it lives it is locked (flock), so that a sweep after a killed run tells a live
// writer's temporary from a dead one's (files/temporary_sweep.hpp).
#pragma once

#include <fcntl.h>

#include <filesystem>
#include <string>

#include "files/descriptor.hpp"

namespace files {

// ".NAME.tmp-" for a destination named NAME: how its temporaries' names start.
std::string temporaryPrefix(const std::filesystem::path& destination);

// The folder a path names its file in, "." for a bare name: where its replacement is made.
std::filesystem::path folderOf(const std::filesystem::path& path);

class Replacement {
  public:
    // `destination` is relative to the folder open as `folder` (AT_FDCWD: the working folder),
    // or absolute; `label` names it in messages ("LABEL: cannot create a temporary file in
    // FOLDER: ..."), FOLDER being the label's own folder.
    Replacement(const std::filesystem::path& destination, std::string label, int folder = AT_FDCWD);
    Replacement(const Replacement&) = delete;
    Replacement& operator=(const Replacement&) = delete;
    ~Replacement();

    int fd() const { return fd_.get(); }
    // Relative to the folder as the destination is: another process (ffmpeg) may write it.
    const std::filesystem::path& temporary() const { return temporary_; }
    // fsync, close, rename over the destination: each checked; on failure the temporary is
    // removed and the destination keeps its old contents.
    void commit();

  private:
    // Locks the temporary; false when a sweep removed its name before the lock was taken.
    bool lockUnderItsName();

    int folder_;
    std::filesystem::path destination_;
    std::string label_;
    std::filesystem::path temporary_;
    FileDescriptor fd_;
    bool committed_ = false;
};

}  // namespace files
