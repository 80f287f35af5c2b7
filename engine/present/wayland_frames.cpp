#include "present/wayland_frames.hpp"

#include <dlfcn.h>
#include <wayland-client.h>

#include <cstring>

#include "core/errno_text.hpp"

namespace crystals {
namespace {

// GLFW's native Wayland accessors, looked up at run time like the X11 ones: a GLFW built for
// X11 only lacks them.
template <typename Function>
Function glfwNative(const char* name) {
    return reinterpret_cast<Function>(dlsym(RTLD_DEFAULT, name));
}

}  // namespace

WaylandFrames::WaylandFrames(GLFWwindow* window) {
    using GetDisplay = wl_display* (*)();
    using GetSurface = wl_surface* (*)(GLFWwindow*);
    const auto getDisplay = glfwNative<GetDisplay>("glfwGetWaylandDisplay");
    const auto getSurface = glfwNative<GetSurface>("glfwGetWaylandWindow");
    if (!getDisplay || !getSurface) return;
    display_ = getDisplay();
    if (display_) surface_ = getSurface(window);
}

WaylandFrames::~WaylandFrames() {
    if (pending_) wl_callback_destroy(pending_);
}

void WaylandFrames::beforePresent() {
    if (!surface_ || pending_) return;
    static const wl_callback_listener listener = {.done = &WaylandFrames::done};
    pending_ = wl_surface_frame(surface_);
    wl_callback_add_listener(pending_, &listener, this);
    presentedAt_.reset();
}

void WaylandFrames::presented(double seconds) {
    if (pending_ && !presentedAt_) presentedAt_ = seconds;
}

bool WaylandFrames::hidden(double seconds) const {
    return pending_ && presentedAt_ && seconds - *presentedAt_ > kHiddenAfter;
}

std::optional<std::string> WaylandFrames::connectionError(bool probe) const {
    if (!display_) return std::nullopt;
    if (probe && wl_display_get_error(display_) == 0) wl_display_roundtrip(display_);
    const int code = wl_display_get_error(display_);
    if (code == 0) return std::nullopt;
    return std::string("the connection to the Wayland compositor was lost (") + errnoText(code) +
           ")";
}

void WaylandFrames::done(void* self, wl_callback* callback, uint32_t) {
    auto* frames = static_cast<WaylandFrames*>(self);
    wl_callback_destroy(callback);
    frames->pending_ = nullptr;
    frames->presentedAt_.reset();
}

}  // namespace crystals
