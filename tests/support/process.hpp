// Child processes for the tests: the crystals program, resgen, spirv-val, xdotool and the X11
// helpers, started with a working folder, log files and environment changes. Every wait has a
// time-out: a child still running then is killed and the running test fails, naming it.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace crystals::test {

struct SpawnOptions {
    std::filesystem::path cwd;     // empty: this process's
    std::filesystem::path log;     // stdout, and stderr unless `errors` is set; empty: /dev/null
    std::filesystem::path errors;  // stderr apart from stdout; empty: into `log`
    // name -> value; nullopt removes the variable
    std::map<std::string, std::optional<std::string>> env;
};

// argv[0] is looked up in PATH when it has no slash; stdin is /dev/null. Throws
// std::runtime_error when the program cannot be started.
pid_t spawn(const std::vector<std::string>& argv, const SpawnOptions& options);
// The exit status; -1 when killed by a signal; nullopt after `timeoutSeconds` (the child is
// still running then, and the caller decides).
std::optional<int> waitFor(pid_t pid, double timeoutSeconds);
// SIGKILL and reap.
void kill(pid_t pid);
// SIGTERM, then SIGKILL after `graceSeconds`; reaped. False when it had to be killed.
bool stop(pid_t pid, double graceSeconds = 5.0);

// What run() returns for a child it killed after its time-out.
inline constexpr int kTimedOut = -2;
// Runs to the end: the exit status, -1 when killed by a signal. After `timeoutSeconds` the
// child is killed, the running test fails saying so, and the result is kTimedOut.
int run(const std::vector<std::string>& argv, const SpawnOptions& options,
        double timeoutSeconds = 300.0);

struct Captured {
    int status = -1;  // as run() returns it
    std::string out, err;
};
// run() with stdout and stderr captured apart (through a scratch folder); options.log and
// options.errors are ignored.
Captured capture(const std::vector<std::string>& argv, const SpawnOptions& options = {},
                 double timeoutSeconds = 300.0);
// stdout of a run that exited 0; empty otherwise.
std::string output(const std::vector<std::string>& argv, double timeoutSeconds = 30.0);

// The whole file; empty when it cannot be read.
std::string readFile(const std::filesystem::path& path);

// User plus system CPU seconds of a process so far (/proc/PID/stat); 0 once it is gone.
double cpuSeconds(pid_t pid);

}  // namespace crystals::test
