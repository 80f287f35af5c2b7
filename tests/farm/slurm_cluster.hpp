// A one-node Slurm of the test's own (Debian 12's Slurm 22.05, munge 0.5.15): munged as the munge
// user, slurmctld and slurmd as root, all in the foreground with their configuration, socket,
// state, spool, logs and pid files in one folder and ports chosen free, so that two runs do not
// meet. Each daemon is stopped by its PID when the cluster goes, whatever the test's outcome.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/non_copyable.hpp"

namespace crystals::test {

// A process started in the foreground, stopped (SIGTERM, then SIGKILL) and reaped by its PID.
class Daemon : NonMovable {
  public:
    Daemon(std::string name, const std::vector<std::string>& argv,
           const std::map<std::string, std::optional<std::string>>& env, std::filesystem::path log);
    ~Daemon();

    // False once it has exited (it is reaped then).
    bool running();
    // "NAME exited: " and the last lines of its output, for a skip or a failure.
    std::string exitReport() const;

  private:
    std::string name_;
    std::filesystem::path log_;
    pid_t pid_ = -1;
};

class OneNodeSlurm : NonMovable {
  public:
    // Starts munged, slurmctld and slurmd in `folder` (an existing folder, which it makes
    // searchable by all for munged: 0711) and waits for the node to be idle.
    // Where they cannot start, skipReason() says why (not root, a program missing, a daemon's
    // own message); where they start but the node never comes up, failure() does.
    explicit OneNodeSlurm(const std::filesystem::path& folder);
    // Cancels what is left of the jobs, then stops slurmd, slurmctld and munged.
    ~OneNodeSlurm();

    const std::string& skipReason() const { return skip_; }
    const std::string& failure() const { return failure_; }
    // SLURM_CONF for the clients (sbatch, sinfo, scancel).
    std::map<std::string, std::optional<std::string>> clientEnv() const;

  private:
    bool startMunge();
    void startSlurm();
    void waitForIdleNode();
    void writeConfig(int controllerPort, int nodePort);

    std::filesystem::path folder_;
    std::string skip_, failure_;
    std::vector<std::unique_ptr<Daemon>> daemons_;  // in start order; stopped in reverse
};

}  // namespace crystals::test
