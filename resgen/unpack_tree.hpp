// The folder `resgen unpack` writes into. An entry's folders are opened one component at a
// time below it (openat with O_NOFOLLOW | O_DIRECTORY), so a symbolic link planted in the tree
// is never followed; each file is written under a temporary name and renamed over its name, so
// a hard or symbolic link there is replaced, never written through, and a file that fails
// leaves the old one untouched.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "files/descriptor.hpp"

namespace resgen {

class UnpackTree {
  public:
    // With `create`, missing folders (the root included) are made as needed; without it
    // nothing is written and only check() may be used.
    UnpackTree(std::filesystem::path root, bool create);

    // Throws res::Error if `name` could not be written without following a link: a folder on
    // its way exists and is a symbolic link or not a folder, or `name` itself is a folder.
    void check(std::string_view name);

    // Writes the file `name` through `fill(fd, label)`, then renames it into place.
    void write(std::string_view name,
               const std::function<void(int fd, const std::string& label)>& fill);

  private:
    int folderOf(std::string_view name);  // -1: a folder is missing (only without create)
    files::FileDescriptor openFolder(int parent, const std::string& component,
                                     const std::filesystem::path& path);

    std::filesystem::path root_;
    bool create_;
    files::FileDescriptor rootFd_;
    // The folders of the last name, outermost first: sorted names share them.
    std::vector<std::pair<std::string, files::FileDescriptor>> chain_;
};

}  // namespace resgen
