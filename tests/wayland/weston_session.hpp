// A headless Weston 10 for the Wayland tests: its own runtime folder (mode 0700) and socket
// name, the pixman renderer (the default one draws nothing) and the desktop shell, started
// by the constructor and stopped by its PID in the destructor. Where Weston cannot start,
// skipReason() gives its own words (the end of its log).
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "core/non_copyable.hpp"
#include "window/test_display.hpp"

namespace crystals::test {

struct WestonConfig {
    int width = 1280, height = 720;
    int scale = 1;        // the output's scale (HiDPI: 2)
    bool outputs = true;  // false: no output at all, so no surface gets frame callbacks
};

class WestonSession : NonMovable {
  public:
    WestonSession(const std::filesystem::path& dir, const WestonConfig& config = {});
    ~WestonSession();

    // Empty once Weston runs; else why it did not start.
    const std::string& skipReason() const { return skipReason_; }
    pid_t pid() const { return pid_; }
    // The environment of a client of this compositor, with the Wayland GLFW of `glfwDir`
    // first on the library path (none when empty: the installed GLFW 3.4) and no X display.
    std::map<std::string, std::optional<std::string>> clientEnv(
        const std::filesystem::path& glfwDir) const;
    // weston-screenshooter's PNG of the whole output, written in a new folder under `dir`;
    // empty when it failed (the reason in `dir`/screenshooter.log).
    std::filesystem::path screenshot(const std::filesystem::path& dir) const;
    // Ends the compositor now with `signal` (what a crash or a logout does to its clients).
    void kill(int signal);

  private:
    std::filesystem::path runtime_, log_;
    std::string socket_;
    pid_t pid_ = -1;
    PrivateXvfb xvfb_{"", 0};  // GLFW 3.4 only (weston_session.cpp, needsASeat)
    std::string skipReason_;
};

}  // namespace crystals::test
