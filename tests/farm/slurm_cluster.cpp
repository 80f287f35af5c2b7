#include "slurm_cluster.hpp"

#include <netinet/in.h>
#include <pwd.h>
#include <sys/socket.h>
#include <sys/vfs.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "support/process.hpp"

namespace fs = std::filesystem;

namespace crystals::test {
namespace {

constexpr const char* kMunged = "/usr/sbin/munged";
constexpr const char* kSlurmctld = "/usr/sbin/slurmctld";
constexpr const char* kSlurmd = "/usr/sbin/slurmd";
constexpr double kStartSeconds = 30.0;
// Each daemon runs under `setpriv --pdeathsig=TERM` (which execs it, the PID stays): a test
// killed outright (ctest's time-out) still ends them, which no destructor would.
constexpr const char* kDeathSignal = "--pdeathsig=TERM";

// Slurm 22.05's slurmd will not start without a cgroup file system on /sys/fs/cgroup, even with
// proctrack/linuxproc and task/none, and a chroot (a pristine Debian root made by debootstrap)
// has none. There it runs in a mount namespace of its own, on a tmpfs with one named cgroup
// hierarchy without controllers where it looks for systemd's: nothing outside it changes, and
// its jobs are tracked by /proc as everywhere else.
constexpr long kCgroup2Magic = 0x63677270, kCgroupMagic = 0x27e0eb, kTmpfsMagic = 0x01021994;

bool hasCgroupFileSystem() {
    struct statfs root {
    }, named{};
    if (::statfs("/sys/fs/cgroup", &root) != 0) return false;
    if (long(root.f_type) == kCgroup2Magic) return true;
    return long(root.f_type) == kTmpfsMagic && ::statfs("/sys/fs/cgroup/systemd", &named) == 0 &&
           long(named.f_type) == kCgroupMagic;
}

std::vector<std::string> slurmdCommand(const std::string& conf, const char* deathSignal,
                                       const char* slurmd) {
    if (hasCgroupFileSystem()) return {"setpriv", deathSignal, slurmd, "-D", "-f", conf};
    return {"setpriv",
            deathSignal,
            "unshare",
            "--mount",
            "--propagation",
            "private",
            "sh",
            "-c",
            "mount -t tmpfs -o size=1M,mode=755 crystals-slurm /sys/fs/cgroup && "
            "mkdir /sys/fs/cgroup/systemd && "
            "mount -t cgroup -o none,name=crystals-slurm cgroup /sys/fs/cgroup/systemd && "
            "exec \"$0\" -D -f \"$1\"",
            slurmd,
            conf};
}

std::string lastLines(const std::string& text, size_t count) {
    size_t start = text.size();
    for (size_t n = 0; n <= count && start > 0; ++n) start = text.rfind('\n', start - 1);
    return start == std::string::npos ? text : text.substr(start + 1);
}

// Whether `program` is found in PATH, as execvp would.
bool inPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    std::string_view rest = path ? path : "/usr/bin:/bin";
    while (true) {
        const size_t end = rest.find(':');
        if (::access((fs::path(rest.substr(0, end)) / program).c_str(), X_OK) == 0) return true;
        if (end == std::string_view::npos) return false;
        rest.remove_prefix(end + 1);
    }
}

// Ports that no one listens on now, distinct: bound to port 0, read, released together.
std::vector<int> freePorts(size_t count) {
    std::vector<int> sockets, ports;
    for (size_t i = 0; i < count; ++i) {
        const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in address{};
        address.sin_family = AF_INET;
        socklen_t length = sizeof address;
        if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
            ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0)
            throw std::runtime_error("no free TCP port to bind");
        sockets.push_back(fd);
        ports.push_back(ntohs(address.sin_port));
    }
    for (int fd : sockets) ::close(fd);
    return ports;
}

// The name slurmd looks for in NodeName: the host name up to its first dot.
std::string shortHostName() {
    char name[256] = {};
    ::gethostname(name, sizeof name - 1);
    const std::string host = name;
    return host.substr(0, host.find('.'));
}

// What is missing for a cluster here, or empty.
std::string missingPrerequisite() {
    if (::geteuid() != 0) return "needs root: munged runs as the munge user, slurmd as root";
    for (const char* daemon : {kMunged, kSlurmctld, kSlurmd})
        if (::access(daemon, X_OK) != 0)
            return std::string("no ") + daemon + " (Debian packages munge, slurmctld, slurmd)";
    for (const char* client : {"sbatch", "sinfo", "scancel", "squeue"})
        if (!inPath(client)) return std::string("no ") + client + " in PATH (slurm-client)";
    if (!inPath("setpriv")) return "no setpriv in PATH (util-linux), to run the daemons";
    if (!::getpwnam("munge")) return "no user munge (made by the package munge)";
    return {};
}

}  // namespace

Daemon::Daemon(std::string name, const std::vector<std::string>& argv,
               const std::map<std::string, std::optional<std::string>>& env, fs::path log)
    : name_(std::move(name)), log_(std::move(log)) {
    pid_ = spawn(argv, {.log = log_, .env = env});
}

Daemon::~Daemon() {
    if (pid_ > 0) stop(pid_, 10.0);
}

bool Daemon::running() {
    if (pid_ <= 0) return false;
    if (waitFor(pid_, 0.0)) pid_ = -1;
    return pid_ > 0;
}

std::string Daemon::exitReport() const {
    return name_ + " exited: " + lastLines(readFile(log_), 8);
}

OneNodeSlurm::OneNodeSlurm(const fs::path& folder) : folder_(folder) {
    skip_ = missingPrerequisite();
    if (!skip_.empty()) return;
    // munged, as munge, must reach its folder: the test's own is root's, 0700.
    fs::permissions(folder_, fs::perms::owner_all | fs::perms::group_exec | fs::perms::others_exec);
    for (const char* sub : {"munge", "state", "spool", "log"}) fs::create_directory(folder_ / sub);
    if (!startMunge()) return;
    startSlurm();
    waitForIdleNode();
}

OneNodeSlurm::~OneNodeSlurm() {
    if (daemons_.size() == 3 && skip_.empty()) {
        // A test that failed half-way may leave tasks running: they end before their slurmd.
        run({"scancel", "--user=root"}, {.env = clientEnv()}, 30.0);
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
        while (!capture({"squeue", "--noheader"}, {.env = clientEnv()}, 30.0).out.empty() &&
               std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    while (!daemons_.empty()) daemons_.pop_back();
}

std::map<std::string, std::optional<std::string>> OneNodeSlurm::clientEnv() const {
    return {{"SLURM_CONF", (folder_ / "slurm.conf").string()}};
}

bool OneNodeSlurm::startMunge() {
    const fs::path dir = folder_ / "munge";
    const passwd* munge = ::getpwnam("munge");
    if (::chown(dir.c_str(), munge->pw_uid, munge->pw_gid) != 0)
        throw std::runtime_error("chown munge " + dir.string());
    // The socket's folder must be searchable by all (munged checks), but not listable.
    fs::permissions(dir, fs::perms::owner_all | fs::perms::group_exec | fs::perms::others_exec);
    // In the foreground munged logs to its standard error, which goes to log/munged.log.
    daemons_.push_back(std::make_unique<Daemon>(
        "munged",
        std::vector<std::string>{"setpriv", kDeathSignal, "--reuid=munge", "--regid=munge",
                                 "--init-groups", kMunged, "--foreground",
                                 "--socket=" + (dir / "socket").string(),
                                 "--pid-file=" + (dir / "munged.pid").string(),
                                 "--seed-file=" + (dir / "munged.seed").string()},
        std::map<std::string, std::optional<std::string>>{}, folder_ / "log" / "munged.log"));
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(10.0);
    while (!fs::exists(dir / "socket")) {
        if (!daemons_.back()->running()) {
            skip_ = daemons_.back()->exitReport();
            return false;
        }
        if (std::chrono::steady_clock::now() > deadline) {
            failure_ = "munged made no socket in 10 s";
            return false;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return true;
}

void OneNodeSlurm::startSlurm() {
    const std::vector<int> ports = freePorts(2);
    writeConfig(ports[0], ports[1]);
    const std::string conf = (folder_ / "slurm.conf").string();
    // -D: in the foreground, so that the PID is the daemon's; -i: no state to recover.
    daemons_.push_back(std::make_unique<Daemon>(
        "slurmctld",
        std::vector<std::string>{"setpriv", kDeathSignal, kSlurmctld, "-D", "-i", "-f", conf},
        clientEnv(), folder_ / "log" / "slurmctld.stderr"));
    daemons_.push_back(std::make_unique<Daemon>("slurmd",
                                                slurmdCommand(conf, kDeathSignal, kSlurmd),
                                                clientEnv(), folder_ / "log" / "slurmd.stderr"));
}

void OneNodeSlurm::waitForIdleNode() {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(kStartSeconds);
    std::string state;
    while (std::chrono::steady_clock::now() < deadline) {
        for (const std::unique_ptr<Daemon>& d : daemons_)
            if (!d->running()) {
                skip_ = d->exitReport();
                return;
            }
        const Captured sinfo =
            capture({"sinfo", "--noheader", "--format=%T"}, {.env = clientEnv()});
        state = sinfo.status == 0 ? sinfo.out : sinfo.err;
        if (state == "idle\n") return;
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    failure_ = "the node is not idle after " + std::to_string(int(kStartSeconds)) +
               " s; sinfo says: " + state + "logs in " + (folder_ / "log").string();
}

void OneNodeSlurm::writeConfig(int controllerPort, int nodePort) {
    const std::string host = shortHostName();
    const std::string dir = folder_.string();
    // CPUs=8 whatever the machine (config_overrides): four tasks of --cpus-per-task=2 at once.
    std::ofstream(folder_ / "slurm.conf")
        << "ClusterName=crystals\n"
        << "SlurmctldHost=" << host << "(127.0.0.1)\n"
        << "SlurmctldPort=" << controllerPort << "\nSlurmdPort=" << nodePort << "\n"
        << "SlurmUser=root\nSlurmdUser=root\n"
        << "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << dir << "/munge/socket\n"
        << "StateSaveLocation=" << dir << "/state\nSlurmdSpoolDir=" << dir << "/spool\n"
        << "SlurmctldPidFile=" << dir << "/slurmctld.pid\nSlurmdPidFile=" << dir << "/slurmd.pid\n"
        << "SlurmctldLogFile=" << dir << "/log/slurmctld.log\n"
        << "SlurmdLogFile=" << dir << "/log/slurmd.log\n"
        << "MailProg=/bin/true\nProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
        << "JobAcctGatherType=jobacct_gather/none\nMpiDefault=none\n"
        << "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core\n"
        << "SlurmdParameters=config_overrides\nReturnToService=2\n"
        << "NodeName=" << host << " NodeAddr=127.0.0.1 CPUs=8 State=UNKNOWN\n"
        << "PartitionName=debug Nodes=" << host << " Default=YES MaxTime=INFINITE State=UP\n";
}

}  // namespace crystals::test
