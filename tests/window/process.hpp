// Child processes for the window tests: the crystals program, xdotool and the X11 helpers,
// started with a working folder, a log file and environment changes; and a private Xvfb
// display for runs that have no DISPLAY.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace crystals::test {

struct SpawnOptions {
    std::filesystem::path cwd;  // empty: the test's own
    std::filesystem::path log;  // stdout and stderr; empty: /dev/null
    // name -> value; nullopt removes the variable
    std::map<std::string, std::optional<std::string>> env;
};

// Throws std::runtime_error when the program cannot be started.
pid_t spawn(const std::vector<std::string>& argv, const SpawnOptions& options);
// The exit status; -1 when killed by a signal; nullopt after `timeoutSeconds` (the child is
// still running then).
std::optional<int> waitFor(pid_t pid, double timeoutSeconds);
// SIGKILL and reap.
void kill(pid_t pid);
// Runs to the end (killed after `timeoutSeconds`, then -2).
int run(const std::vector<std::string>& argv, const SpawnOptions& options,
        double timeoutSeconds = 300.0);
// Runs and returns stdout (stderr dropped); empty on failure.
std::string output(const std::vector<std::string>& argv, double timeoutSeconds = 30.0);
std::string readFile(const std::filesystem::path& path);

struct PrivateXvfb {
    std::string name;  // ":N"
    pid_t pid;
};
// Xvfb on a free display number, 1920x1080x24; throws std::runtime_error when none is free.
PrivateXvfb startXvfb();
// SIGTERM, then SIGKILL after 5 s; reaped.
void stopProcess(pid_t pid);

// A display for the tests: $DISPLAY when set, else a private Xvfb started on a free number
// (stopped by the destructor).
class TestDisplay {
  public:
    TestDisplay();
    ~TestDisplay();
    const std::string& name() const { return name_; }

  private:
    std::string name_;
    pid_t xvfb_ = -1;
};

}  // namespace crystals::test
