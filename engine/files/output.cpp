#include "files/output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

#include "files/error.hpp"

namespace files {

Output::Output(const std::filesystem::path& path) : Output(resolveDestination(path)) {}

Output::Output(Destination destination) : destination_(std::move(destination)) {
    switch (destination_.kind) {
        case Destination::Kind::replaced:
            replacement_ =
                std::make_unique<Replacement>(destination_.path, destination_.path.string());
            break;
        case Destination::Kind::inPlace: {
            const int fd = ::open(destination_.path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
            if (fd < 0) fail(destination_.label, "cannot open for writing", errno);
            inPlace_ = FileDescriptor(fd);
            break;
        }
        case Destination::Kind::descriptor:
            break;
    }
}

Output Output::replacing(const std::filesystem::path& path) {
    Destination destination = resolveDestination(path);
    if (destination.kind != Destination::Kind::replaced)
        throw Error(path.string() +
                        ": not a regular file: refusing to replace it with one (write it in place)",
                    "not a regular file");
    return Output(std::move(destination));
}

Output Output::ownFile(const std::filesystem::path& path) {
    return Output(Destination{Destination::Kind::replaced, path.string(), path});
}

int Output::fd() const {
    if (replacement_) return replacement_->fd();
    if (inPlace_) return inPlace_.get();
    return destination_.fd;
}

std::filesystem::path Output::temporary() const {
    if (!replacement_) return {};
    return replacement_->temporary();
}

bool Output::isTerminal() const {
    return ::isatty(fd()) == 1;
}

void Output::write(std::span<const std::byte> bytes) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd(), bytes.data(), bytes.size());
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) fail(destination_.label, "write failed", errno);
        if (n == 0) throw Error(destination_.label + ": write failed: no progress", "no progress");
        bytes = bytes.subspan(static_cast<std::size_t>(n));
    }
}

void Output::commit() {
    if (replacement_) {
        replacement_->commit();
        replacement_.reset();
    } else if (inPlace_) {
        inPlace_.close(destination_.label);
    }
}

}  // namespace files
