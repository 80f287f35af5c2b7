#include "managed_display.hpp"

#include <X11/Xlib.h>

#include <chrono>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "support/process.hpp"

namespace crystals::test {
namespace {

// A window manager selects the root window's substructure redirection, which only one client
// may hold. The root's event masks of all clients show it once twm holds it; reading them takes
// nothing, where asking for the redirection here would hold it for a moment and make twm's own
// request fail ("another window manager is already running") if they met.
bool windowManagerRuns(const std::string& name) {
    Display* display = XOpenDisplay(name.c_str());
    if (!display) return false;
    XWindowAttributes root{};
    const bool read = XGetWindowAttributes(display, DefaultRootWindow(display), &root) != 0;
    XCloseDisplay(display);
    return read && (root.all_event_masks & SubstructureRedirectMask) != 0;
}

}  // namespace

ManagedDisplay::ManagedDisplay(const std::filesystem::path& dir) : xvfb_(startXvfb()) {
    // New windows go where they ask, without the interactive placement twm does by default.
    const std::filesystem::path rc = dir / "twmrc";
    std::ofstream(rc) << "RandomPlacement\nUsePPosition \"on\"\n";
    twm_ = spawn({"twm", "-display", xvfb_.name, "-f", rc.string()}, {dir, dir / "twm.log", {}});
    for (int i = 0; i < 100; ++i) {
        if (windowManagerRuns(xvfb_.name)) return;
        if (waitFor(twm_, 0.0)) break;  // twm exited
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    stop(twm_);
    stop(xvfb_.pid);
    throw std::runtime_error("twm did not start managing " + xvfb_.name + " (see " +
                             (dir / "twm.log").string() +
                             "; scripts/test installs the twm package)");
}

ManagedDisplay::~ManagedDisplay() {
    stop(twm_);
    stop(xvfb_.pid);
}

}  // namespace crystals::test
