#include "process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace crystals::test {

pid_t spawn(const std::vector<std::string>& argv, const SpawnOptions& options) {
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e) {
        const std::string entry = *e;
        const std::string name = entry.substr(0, entry.find('='));
        if (!options.env.count(name)) env.push_back(entry);
    }
    for (const auto& [name, value] : options.env)
        if (value) env.push_back(name + "=" + *value);
    std::vector<char*> args, envp;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
    envp.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const std::string log = options.log.empty() ? "/dev/null" : options.log.string();
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    if (!options.cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, options.cwd.c_str());
    pid_t pid = -1;
    const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
    return pid;
}

std::optional<int> waitFor(pid_t pid, double timeoutSeconds) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
    while (true) {
        int status = 0;
        const pid_t done = waitpid(pid, &status, WNOHANG);
        if (done == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        if (done < 0) return -1;
        if (std::chrono::steady_clock::now() > deadline) return std::nullopt;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

void kill(pid_t pid) {
    ::kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
}

int run(const std::vector<std::string>& argv, const SpawnOptions& options, double timeoutSeconds) {
    const pid_t pid = spawn(argv, options);
    if (auto status = waitFor(pid, timeoutSeconds)) return *status;
    kill(pid);
    return -2;
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string output(const std::vector<std::string>& argv, double timeoutSeconds) {
    char name[] = "/tmp/crystals-window-test-XXXXXX";
    const int fd = mkstemp(name);
    if (fd < 0) return {};
    close(fd);
    // stdout only: stderr goes to the same file in spawn(), so xdotool's rare warnings would
    // mix in; callers parse numbers and ids, which those warnings do not start with.
    SpawnOptions options;
    options.log = name;
    const int status = run(argv, options, timeoutSeconds);
    std::string text = status == 0 ? readFile(name) : std::string();
    std::filesystem::remove(name);
    return text;
}

PrivateXvfb startXvfb() {
    for (int n = 140; n < 200; ++n) {
        // snprintf, not string concatenation: GCC 12 misreports the latter (-Wrestrict).
        char socket[64], lock[64];
        std::snprintf(socket, sizeof socket, "/tmp/.X11-unix/X%d", n);
        std::snprintf(lock, sizeof lock, "/tmp/.X%d-lock", n);
        if (std::filesystem::exists(socket) || std::filesystem::exists(lock)) continue;
        char name[16];
        std::snprintf(name, sizeof name, ":%d", n);
        const pid_t pid =
            spawn({"Xvfb", name, "-screen", "0", "1920x1080x24", "-nolisten", "tcp"}, {});
        for (int i = 0; i < 100 && !std::filesystem::exists(socket); ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (waitFor(pid, 0.0)) continue;  // exited: the number was taken after all
        return {name, pid};
    }
    throw std::runtime_error("no free X display number for Xvfb in :140..:199");
}

void stopProcess(pid_t pid) {
    ::kill(pid, SIGTERM);
    if (!waitFor(pid, 5.0)) kill(pid);
}

TestDisplay::TestDisplay() {
    if (const char* d = std::getenv("DISPLAY"); d && *d) {
        name_ = d;
        return;
    }
    const PrivateXvfb x = startXvfb();
    name_ = x.name;
    xvfb_ = x.pid;
    setenv("DISPLAY", name_.c_str(), 1);
}

TestDisplay::~TestDisplay() {
    if (xvfb_ > 0) {
        stopProcess(xvfb_);
        unsetenv("DISPLAY");
    }
}

}  // namespace crystals::test
