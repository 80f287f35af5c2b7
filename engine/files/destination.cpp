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

bool isLink(const std::filesystem::path& path) {
    struct stat st {};
    return ::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode);
}

}  // namespace

Destination resolveDestination(const std::filesystem::path& path) {
    const std::string label = outputLabel(path.string());
    if (const auto fd = namedDescriptor(path.string())) {
        checkWritableDescriptor(*fd, label);
        return {Destination::Kind::descriptor, label, path, *fd};
    }
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        const int err = errno;
        if (err != ENOENT) fail(label, "cannot stat", err);
        if (isLink(path)) {
            const std::string cause =
                "a symbolic link to a missing file: refusing to create a file through it "
                "(remove the link, or name its target)";
            throw Error(label + ": " + cause, cause);
        }
        return {Destination::Kind::replaced, label, path};
    }
    if (S_ISREG(st.st_mode))
        return {Destination::Kind::replaced, label, isLink(path) ? linkTarget(path, label) : path};
    if (S_ISDIR(st.st_mode))
        throw Error(label + ": a folder: expected a file name", "it is a folder");
    return {Destination::Kind::inPlace, label, path};
}

}  // namespace files
