#include "files/output.hpp"

#include <fcntl.h>
#include <limits.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include "core/interrupt_flag.hpp"
#include "files/error.hpp"

namespace files {
namespace {

// How often a wait for a reader, or for room in a pipe, looks at the interrupt flag.
constexpr int kPollMs = 20;

void throwIfInterrupted() {
    if (crystals::interruptReceived() != 0) throw crystals::Interrupted();
}

// A file written in place: opened without waiting (O_NONBLOCK), so that a FIFO without a
// reader (ENXIO) is retried while no signal came, then made blocking again for its writers
// (resgen's sinks write to the descriptor themselves; write() below polls first).
FileDescriptor openInPlace(const std::filesystem::path& path, const std::string& label) {
    int fd;
    while ((fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK)) < 0) {
        if (errno != ENXIO && errno != EINTR) fail(label, "cannot open for writing", errno);
        throwIfInterrupted();
        ::poll(nullptr, 0, kPollMs);
    }
    FileDescriptor owned(fd);
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0)
        fail(label, "cannot set blocking mode", errno);
    return owned;
}

// Whether writes to `fd` can wait for a reader: anything but a regular file (a pipe, a FIFO,
// a socket, a device).
bool mayBlock(int fd) {
    struct stat st {};
    return ::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode);
}

// Waits until `fd` takes bytes, polling the interrupt flag.
void waitWritable(int fd) {
    for (;;) {
        throwIfInterrupted();
        pollfd ready{fd, POLLOUT, 0};
        if (::poll(&ready, 1, kPollMs) > 0) return;  // an error or hang-up shows on the write
    }
}

}  // namespace

Output::Output(const std::filesystem::path& path) : Output(resolveDestination(path)) {}

Output::Output(Destination destination) : destination_(std::move(destination)) {
    switch (destination_.kind) {
        case Destination::Kind::replaced:
            replacement_ =
                std::make_unique<Replacement>(destination_.path, destination_.path.string());
            break;
        case Destination::Kind::inPlace:
            inPlace_ = openInPlace(destination_.path, destination_.label);
            break;
        case Destination::Kind::descriptor:
            break;
    }
    mayBlock_ = destination_.kind != Destination::Kind::replaced && mayBlock(fd());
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
        // What may block is written PIPE_BUF bytes at a time once poll() says it takes them,
        // which a pipe with room does without waiting: a signal is seen between the writes.
        std::size_t size = bytes.size();
        if (mayBlock_) {
            waitWritable(fd());
            size = std::min<std::size_t>(size, PIPE_BUF);
        }
        const ssize_t n = ::write(fd(), bytes.data(), size);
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
