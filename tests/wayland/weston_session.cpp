#include "weston_session.hpp"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>

#include "support/process.hpp"

namespace fs = std::filesystem;

namespace crystals::test {
namespace {

// The last `lines` lines of `text`.
std::string tail(const std::string& text, int lines) {
    size_t at = text.size();
    for (int i = 0; i <= lines && at != std::string::npos && at > 0; ++i)
        at = text.rfind('\n', at - 1);
    return at == std::string::npos ? text : text.substr(at + 1);
}

// GLFW 3.4 crashes in glfwInit on a compositor without a wl_seat (GLFW issue 2517), and
// Weston's headless back end has none: there Weston runs its x11 back end, in a window of a
// private Xvfb, whose X input is its seat. GLFW 3.3 keeps the headless back end.
bool needsASeat() {
    return CRYSTALS_WAYLAND_NEEDS_A_SEAT != 0;
}

}  // namespace

WestonSession::WestonSession(const fs::path& dir, const WestonConfig& config)
    : runtime_(dir / "runtime"), log_(dir / "weston.log") {
    static std::atomic<int> count = 0;
    socket_ = "crystals-test-" + std::to_string(getpid()) + "-" + std::to_string(count++);
    fs::create_directories(runtime_);
    ::chmod(runtime_.c_str(), 0700);  // Weston refuses a runtime folder others can read
    // Weston's defaults, without its animations: the shell's start-up fade from black would
    // still be darkening the output (by a few levels) when a test takes its screenshot on a
    // slow machine.
    const fs::path ini = dir / "weston.ini";
    std::ofstream(ini) << "[shell]\nstartup-animation=none\nanimation=none\n"
                          "close-animation=none\nfocus-animation=none\n";
    const bool x11 = needsASeat();
    std::vector<std::string> argv = {
        "weston",
        x11 ? "--backend=x11-backend.so" : "--backend=headless-backend.so",
        "--use-pixman",
        "--width=" + std::to_string(config.width),
        "--height=" + std::to_string(config.height),
        "--scale=" + std::to_string(config.scale),
        "--socket=" + socket_,
        "--debug",  // weston-screenshooter needs it
        "--config=" + ini.string(),
        "--idle-time=0"};
    if (!config.outputs) argv.push_back(x11 ? "--output-count=0" : "--no-outputs");
    std::map<std::string, std::optional<std::string>> env = {
        {"XDG_RUNTIME_DIR", runtime_.string()}};
    if (x11) {
        try {
            xvfb_ = startXvfb();
        } catch (const std::exception& e) {
            skipReason_ = std::string("no X server for Weston's x11 back end: ") + e.what();
            return;
        }
        env["DISPLAY"] = xvfb_.name;
    }
    try {
        pid_ = spawn(argv, {.cwd = dir, .log = log_, .env = env});
    } catch (const std::exception& e) {
        skipReason_ = std::string("weston did not start: ") + e.what();
        return;
    }
    // Ready once its socket is there and the shell's client was launched.
    for (int i = 0; i < 400; ++i) {
        if (const auto status = waitFor(pid_, 0.0)) {
            pid_ = -1;
            skipReason_ = "weston exited with status " + std::to_string(*status) + ": " +
                          tail(readFile(log_), 8);
            return;
        }
        if (fs::exists(runtime_ / socket_) &&
            readFile(log_).find("launching '") != std::string::npos) {
            std::this_thread::sleep_for(std::chrono::milliseconds(300));
            return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    stop(pid_);
    pid_ = -1;
    skipReason_ = "weston did not open its socket in 20 s: " + tail(readFile(log_), 8);
}

WestonSession::~WestonSession() {
    if (pid_ > 0) stop(pid_);
    if (xvfb_.pid > 0) stop(xvfb_.pid);
}

std::map<std::string, std::optional<std::string>> WestonSession::clientEnv(
    const fs::path& glfwDir) const {
    return {{"XDG_RUNTIME_DIR", runtime_.string()},
            {"WAYLAND_DISPLAY", socket_},
            {"DISPLAY", std::nullopt},
            {"LD_LIBRARY_PATH",
             glfwDir.empty() ? std::nullopt : std::optional<std::string>(glfwDir.string())}};
}

fs::path WestonSession::screenshot(const fs::path& dir) const {
    static std::atomic<int> count = 0;
    const fs::path out = dir / ("compositor-" + std::to_string(count++));
    fs::create_directories(out);
    auto env = clientEnv({});
    env.erase("LD_LIBRARY_PATH");
    if (run({"weston-screenshooter"}, {.cwd = out, .log = dir / "screenshooter.log", .env = env},
            30.0) != 0)
        return {};
    for (const auto& entry : fs::directory_iterator(out))
        if (entry.path().extension() == ".png") return entry.path();
    return {};
}

void WestonSession::kill(int signal) {
    if (pid_ <= 0) return;
    ::kill(pid_, signal);
    if (!waitFor(pid_, 10.0)) test::kill(pid_);
    pid_ = -1;
    if (xvfb_.pid > 0) stop(xvfb_.pid);
    xvfb_ = {};
}

}  // namespace crystals::test
