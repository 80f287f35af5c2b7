#include "support/process.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "support/temp_dir.hpp"

extern char** environ;

namespace crystals::test {
namespace {

std::string commandLine(const std::vector<std::string>& argv) {
    std::string text;
    for (const auto& a : argv) text += (text.empty() ? "" : " ") + a;
    return text;
}

}  // namespace

pid_t spawn(const std::vector<std::string>& argv, const SpawnOptions& options) {
    if (argv.empty()) throw std::runtime_error("spawn: no program");
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e) {
        const std::string entry = *e;
        if (!options.env.count(entry.substr(0, entry.find('=')))) env.push_back(entry);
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
    const int flags = O_WRONLY | O_CREAT | O_TRUNC;
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), flags, 0644);
    if (options.errors.empty())
        posix_spawn_file_actions_adddup2(&actions, 1, 2);
    else
        posix_spawn_file_actions_addopen(&actions, 2, options.errors.c_str(), flags, 0644);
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

bool stop(pid_t pid, double graceSeconds) {
    ::kill(pid, SIGTERM);
    if (waitFor(pid, graceSeconds)) return true;
    kill(pid);
    return false;
}

int run(const std::vector<std::string>& argv, const SpawnOptions& options, double timeoutSeconds) {
    const pid_t pid = spawn(argv, options);
    if (auto status = waitFor(pid, timeoutSeconds)) return *status;
    kill(pid);
    ADD_FAILURE() << "still running after " << timeoutSeconds
                  << " s, killed: " << commandLine(argv);
    return kTimedOut;
}

Captured capture(const std::vector<std::string>& argv, const SpawnOptions& options,
                 double timeoutSeconds) {
    const TempDir io(TempDir::OnFailure::remove);
    SpawnOptions captured = options;
    captured.log = io / "stdout";
    captured.errors = io / "stderr";
    Captured result;
    result.status = run(argv, captured, timeoutSeconds);
    result.out = readFile(captured.log);
    result.err = readFile(captured.errors);
    return result;
}

std::string output(const std::vector<std::string>& argv, double timeoutSeconds) {
    const Captured c = capture(argv, {}, timeoutSeconds);
    return c.status == 0 ? c.out : std::string();
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

double cpuSeconds(pid_t pid) {
    const std::string stat = readFile("/proc/" + std::to_string(pid) + "/stat");
    if (stat.empty()) return 0.0;
    std::istringstream fields(stat.substr(stat.rfind(')') + 2));
    std::string field;
    double ticks = 0;
    for (int i = 3; i <= 15 && fields >> field; ++i)
        if (i >= 14) ticks += std::stod(field);  // utime, stime
    return ticks / double(sysconf(_SC_CLK_TCK));
}

}  // namespace crystals::test
