#include "files/temporary_sweep.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <map>
#include <set>

#include "core/errno_text.hpp"
#include "files/descriptor.hpp"
#include "files/error.hpp"
#include "files/replacement.hpp"

namespace files {
namespace {

// The temporaries' name prefixes (".NAME.tmp-") of the destinations, by folder.
std::map<std::filesystem::path, std::set<std::string>> prefixesByFolder(
    std::span<const std::filesystem::path> destinations) {
    std::map<std::filesystem::path, std::set<std::string>> folders;
    for (const std::filesystem::path& d : destinations) {
        const std::filesystem::path parent = d.parent_path();
        folders[parent.empty() ? "." : parent].insert(temporaryPrefix(d));
    }
    return folders;
}

// A temporary's name ".NAME.tmp-PID-N" up to its ".tmp-"; empty for any other name.
std::string prefixOf(const std::string& name) {
    const size_t tmp = name.rfind(".tmp-");
    if (name.empty() || name[0] != '.' || tmp == std::string::npos) return {};
    return name.substr(0, tmp + 5);
}

// Removes `path` when a lock on it can be taken, i.e. its writer is gone; the lock is held
// across the unlink, and the name checked to be still the file locked.
void sweepOne(const std::filesystem::path& path, TemporarySweep& sweep) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return;  // gone meanwhile (its writer renamed it), or not ours to open
    const FileDescriptor file(fd);
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) != 0 || !S_ISREG(held.st_mode)) return;
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        if (errno == EWOULDBLOCK)
            ++sweep.held;
        else
            sweep.untested.push_back(path.string() +
                                     ": cannot lock it: " + crystals::errnoText(errno));
        return;
    }
    if (::lstat(path.c_str(), &named) != 0 || named.st_ino != held.st_ino ||
        named.st_dev != held.st_dev)
        return;  // renamed into place or replaced since it was opened
    if (::unlink(path.c_str()) == 0) ++sweep.removed;
}

}  // namespace

TemporarySweep sweepTemporaries(std::span<const std::filesystem::path> destinations) {
    TemporarySweep sweep;
    for (const auto& [folder, prefixes] : prefixesByFolder(destinations)) {
        std::error_code ec;
        for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end;
             it.increment(ec)) {
            const std::string name = it->path().filename().string();
            if (prefixes.count(prefixOf(name)) > 0) sweepOne(folder / name, sweep);
        }
    }
    return sweep;
}

}  // namespace files
