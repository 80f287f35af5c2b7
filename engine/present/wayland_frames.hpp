// The window's Wayland surface, for a GLFW built for Wayland: whether the compositor still
// shows it (frame callbacks) and whether the connection to the compositor holds. On X11, or
// with a GLFW built for X11 only, there is no such surface and both say nothing.
//
// Why: a compositor stops sending frame callbacks to a surface it does not show (minimised,
// hidden, on no output), and Mesa's swapchain without vsync (MAILBOX, IMMEDIATE) never waits
// for them, so the loop would render frames nobody sees as fast as the CPU allows. GLFW 3.3
// also turns a lost connection into a close request, which would end the run as a clean quit.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/non_copyable.hpp"

struct GLFWwindow;
struct wl_callback;
struct wl_display;
struct wl_surface;

namespace crystals {

class WaylandFrames : NonMovable {
  public:
    // Seconds without a frame callback after a presented frame before the surface counts as
    // not shown: many refreshes, so a busy compositor does not pause a visible window.
    static constexpr double kHiddenAfter = 0.5;

    explicit WaylandFrames(GLFWwindow* window);
    ~WaylandFrames();

    // Before a frame is presented: asks for a callback when the compositor next shows the
    // surface, unless one is pending (the request goes with the swapchain's next commit).
    void beforePresent();
    // After a frame was presented, at `seconds` on the caller's clock.
    void presented(double seconds);
    // Whether no callback came for kHiddenAfter seconds after the frame that asked for it.
    bool hidden(double seconds) const;
    // Why the connection to the compositor failed; nullopt while it holds (and on X11).
    // `probe`: a round trip first, since a write that failed (EPIPE) records no error until
    // something is read; GLFW then only asks the window to close.
    std::optional<std::string> connectionError(bool probe = false) const;

  private:
    static void done(void* self, wl_callback* callback, uint32_t time);

    wl_display* display_ = nullptr;
    wl_surface* surface_ = nullptr;
    wl_callback* pending_ = nullptr;
    std::optional<double> presentedAt_;  // of the frame whose callback is pending
};

}  // namespace crystals
