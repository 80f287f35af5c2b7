#include "files/destination.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdlib>
#include <memory>

#include "files/descriptor_name.hpp"
#include "files/error.hpp"

namespace files {
namespace {

// A link's final target, every link on the way resolved.
std::filesystem::path linkTarget(const std::filesystem::path& link, const std::string& label) {
    const std::unique_ptr<char, decltype(&std::free)> target(::realpath(link.c_str(), nullptr),
                                                             &std::free);
    if (!target) fail(label, "cannot resolve the symbolic link", errno);
    return target.get();
}

}  // namespace

Destination resolveDestination(const std::filesystem::path& path) {
    const std::string label = outputLabel(path.string());
    if (const auto fd = namedDescriptor(path.string())) {
        checkWritableDescriptor(*fd, label);
        return {Destination::Kind::descriptor, label, path, *fd};
    }
    // The name itself first: only a link needs a second look, at what it leads to.
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) {
        const int err = errno;
        if (err != ENOENT) fail(label, "cannot stat", err);
        return {Destination::Kind::replaced, label, path};
    }
    const bool link = S_ISLNK(st.st_mode);
    if (link && ::stat(path.c_str(), &st) != 0) {
        const int err = errno;
        if (err != ENOENT) fail(label, "cannot stat", err);
        const std::string cause =
            "a symbolic link to a missing file: refusing to create a file through it "
            "(remove the link, or name its target)";
        throw Error(label + ": " + cause, cause);
    }
    if (S_ISREG(st.st_mode))
        return {Destination::Kind::replaced, label, link ? linkTarget(path, label) : path};
    if (S_ISDIR(st.st_mode))
        throw Error(label + ": a folder: expected a file name", "it is a folder");
    return {Destination::Kind::inPlace, label, path};
}

}  // namespace files
