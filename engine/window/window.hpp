// The GLFW side of the desktop demo: the library's lifetime, one window with its Vulkan
// surface, full screen on the primary monitor and back. Sizes for rendering come from the
// framebuffer, never the window, so HiDPI screens render at full resolution.
#pragma once

#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/non_copyable.hpp"
#include "vk/handle.hpp"

struct GLFWwindow;

namespace crystals {

// No window could be opened (no display, glfwInit failed, no Vulkan surface): exit code 4,
// after which scripts/run falls back to --headless.
class NoWindowError : public Error {
  public:
    using Error::Error;
};

// glfwInit and glfwTerminate. Throws NoWindowError naming GLFW's own reason.
class GlfwLibrary : NonMovable {
  public:
    GlfwLibrary();
    ~GlfwLibrary();

    // The instance extensions a window surface needs on this platform (X11 or Wayland).
    std::vector<std::string> surfaceExtensions() const;
};

struct WindowConfig {
    uint32_t width = 0, height = 0;  // window units (screen coordinates)
    std::string title;
    bool fullscreen = false;
};

class Window : NonMovable {
  public:
    Window(const GlfwLibrary& glfw, const WindowConfig& config);
    ~Window();

    GLFWwindow* handle() const { return window_; }
    // Pixels of the framebuffer; 0x0 while minimised.
    VkExtent2D framebufferExtent() const;
    // Screen coordinates (what cursor positions are in).
    VkExtent2D windowSize() const;
    // The monitor's scale for text and sizes (2 on a typical HiDPI screen), the larger axis.
    float contentScale() const;
    bool iconified() const;
    bool fullscreen() const { return fullscreen_; }
    void toggleFullscreen();
    void setTitle(const std::string& title);

  private:
    GLFWwindow* window_ = nullptr;
    bool fullscreen_ = false;
    int windowedX_ = 0, windowedY_ = 0, windowedW_ = 0, windowedH_ = 0;
};

// The window's Vulkan surface, destroyed before the instance.
class Surface {
  public:
    Surface(VkInstance instance, const Window& window);
    VkSurfaceKHR get() const { return surface_; }
    operator VkSurfaceKHR() const { return surface_; }  // NOLINT

  private:
    vk::UniqueSurface surface_;
};

}  // namespace crystals
