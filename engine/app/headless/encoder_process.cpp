#include "app/headless/encoder_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <optional>
#include <thread>

#include "app/shared/interrupt.hpp"
#include "core/errno_text.hpp"
#include "core/error.hpp"

extern char** environ;

namespace crystals {
namespace {

// How often a blocked write or wait looks at the interrupt flag.
constexpr int kPollMs = 20;
// How long a stopped encoder has to exit once its input is closed, before it is killed.
constexpr auto kGrace = std::chrono::milliseconds(250);
// The tail of its standard error that is quoted.
constexpr size_t kErrorTailBytes = 4096;

// The wait status once `pid` exited; nullopt while it runs; -1 when it cannot be waited for.
std::optional<int> exited(pid_t pid) {
    int status = 0;
    pid_t r;
    while ((r = ::waitpid(pid, &status, WNOHANG)) < 0 && errno == EINTR) {
    }
    if (r == pid) return status;
    if (r < 0) return -1;
    return std::nullopt;
}

[[noreturn]] void failToStart(const std::string& program, const std::string& why) {
    throw Error("cannot start " + program + ": " + why);
}

}  // namespace

EncoderProcess::EncoderProcess(const std::vector<std::string>& argv) {
    const std::string& program = argv.at(0);
    errors_ = ::memfd_create("encoder-stderr", MFD_CLOEXEC);
    if (errors_ < 0) failToStart(program, std::string("memfd_create: ") + errnoText(errno));
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) {
        ::close(errors_);
        failToStart(program, std::string("pipe2: ") + errnoText(errno));
    }
    std::vector<std::string> args = argv;
    std::vector<char*> pointers;
    for (std::string& a : args) pointers.push_back(a.data());
    pointers.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, errors_, STDERR_FILENO);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    // A process group of its own: a Ctrl-C on the terminal reaches crystals, which decides.
    posix_spawnattr_setpgroup(&attributes, 0);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    const int error =
        ::posix_spawn(&pid_, program.c_str(), &actions, &attributes, pointers.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    ::close(fds[0]);
    if (error != 0) {
        ::close(fds[1]);
        ::close(errors_);
        pid_ = -1;
        failToStart(program, errnoText(error));
    }
    input_ = fds[1];
    // Writes never block: feed() polls, so that a signal is seen while the child does not read.
    ::fcntl(input_, F_SETFL, ::fcntl(input_, F_GETFL) | O_NONBLOCK);
    // A write to a child that has ended must fail with EPIPE, not kill crystals.
    ::signal(SIGPIPE, SIG_IGN);
}

EncoderProcess::~EncoderProcess() {
    stop();
    if (errors_ >= 0) ::close(errors_);
}

void EncoderProcess::closeInput() {
    if (input_ >= 0) ::close(input_);
    input_ = -1;
}

int EncoderProcess::feed(std::span<const uint8_t> bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        if (interruptReceived() != 0) throw Interrupted();
        const ssize_t n = ::write(input_, bytes.data() + done, bytes.size() - done);
        if (n > 0) {
            done += static_cast<size_t>(n);
        } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
            pollfd ready{input_, POLLOUT, 0};
            ::poll(&ready, 1, kPollMs);  // a hang-up shows as EPIPE on the next write
        } else if (!(n < 0 && errno == EINTR)) {
            return n < 0 ? errno : EIO;
        }
    }
    return 0;
}

int EncoderProcess::finish() {
    closeInput();
    for (;;) {
        if (const auto status = exited(pid_)) {
            pid_ = -1;
            return *status;
        }
        if (interruptReceived() != 0) throw Interrupted();
        std::this_thread::sleep_for(std::chrono::milliseconds(kPollMs));
    }
}

void EncoderProcess::stop() {
    closeInput();
    if (pid_ <= 0) return;
    const auto deadline = std::chrono::steady_clock::now() + kGrace;
    bool reaped = false;
    while (!(reaped = exited(pid_).has_value()) && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (!reaped) {
        ::kill(pid_, SIGKILL);  // ends a stopped (SIGSTOP) process too
        int status = 0;
        while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
        }
    }
    pid_ = -1;
}

std::string EncoderProcess::lastErrorLines(size_t count) const {
    struct stat st {};
    if (errors_ < 0 || ::fstat(errors_, &st) != 0 || st.st_size <= 0) return "";
    const size_t size = static_cast<size_t>(st.st_size);
    const size_t length = std::min(size, kErrorTailBytes);
    std::string tail(length, '\0');
    const ssize_t n = ::pread(errors_, tail.data(), length, static_cast<off_t>(size - length));
    tail.resize(n > 0 ? static_cast<size_t>(n) : 0);
    std::vector<std::string> lines;
    size_t begin = 0;
    while (begin < tail.size()) {
        const size_t end = std::min(tail.find('\n', begin), tail.size());
        std::string line = tail.substr(begin, end - begin);
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
        if (!line.empty()) lines.push_back(std::move(line));
        begin = end + 1;
    }
    std::string joined;
    for (size_t i = lines.size() > count ? lines.size() - count : 0; i < lines.size(); ++i)
        joined += (joined.empty() ? "" : "; ") + lines[i];
    return joined;
}

std::string waitStatusText(int status) {
    if (status < 0) return "not reaped";
    if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
    if (WIFSIGNALED(status))
        return std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
               ::strsignal(WTERMSIG(status)) + ")";
    return "status " + std::to_string(status);
}

}  // namespace crystals
