#include "managed_display.hpp"

#include <X11/Xlib.h>

#include <chrono>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "support/process.hpp"

namespace crystals::test {
namespace {

bool g_redirectRefused = false;
int onError(Display*, XErrorEvent* error) {
    g_redirectRefused = error->error_code == BadAccess;
    return 0;
}

// A window manager holds the root window's substructure redirection, which only one client
// may select: asking for it is refused while one runs.
bool windowManagerRuns(const std::string& name) {
    Display* display = XOpenDisplay(name.c_str());
    if (!display) return false;
    g_redirectRefused = false;
    const auto previous = XSetErrorHandler(onError);
    XSelectInput(display, DefaultRootWindow(display), SubstructureRedirectMask);
    XSync(display, False);
    XSetErrorHandler(previous);
    XCloseDisplay(display);
    return g_redirectRefused;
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
