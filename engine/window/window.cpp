#include "window/window.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>

#include "vk/check.hpp"

namespace crystals {
namespace {

std::string glfwReason() {
    const char* description = nullptr;
    const int code = glfwGetError(&description);
    if (code == GLFW_NO_ERROR) return "no reason given";
    return description ? description : "GLFW error " + std::to_string(code);
}

}  // namespace

GlfwLibrary::GlfwLibrary() {
    if (!glfwInit())
        throw NoWindowError("no window could be opened (glfwInit: " + glfwReason() + ")");
    if (!glfwVulkanSupported()) {
        const std::string reason = glfwReason();
        glfwTerminate();
        throw NoWindowError("GLFW finds no Vulkan loader with window-surface support (" + reason +
                            ")");
    }
}

GlfwLibrary::~GlfwLibrary() {
    glfwTerminate();
}

std::vector<std::string> GlfwLibrary::surfaceExtensions() const {
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (!names)
        throw NoWindowError("the Vulkan loader lacks the surface extensions for this display (" +
                            glfwReason() + ")");
    return {names, names + count};
}

Window::Window(const GlfwLibrary&, const WindowConfig& config) : fullscreen_(config.fullscreen) {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    GLFWmonitor* monitor = nullptr;
    int width = static_cast<int>(config.width), height = static_cast<int>(config.height);
    windowedW_ = width;
    windowedH_ = height;
    if (config.fullscreen) {
        monitor = glfwGetPrimaryMonitor();
        if (const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr) {
            width = mode->width;
            height = mode->height;
        } else {
            fullscreen_ = false;  // no monitor to fill: a window of the asked size instead
            monitor = nullptr;
        }
    }
    window_ = glfwCreateWindow(width, height, config.title.c_str(), monitor, nullptr);
    if (!window_)
        throw NoWindowError("no window could be opened (glfwCreateWindow: " + glfwReason() + ")");
}

Window::~Window() {
    glfwDestroyWindow(window_);
}

VkExtent2D Window::framebufferExtent() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {static_cast<uint32_t>(std::max(w, 0)), static_cast<uint32_t>(std::max(h, 0))};
}

VkExtent2D Window::windowSize() const {
    int w = 0, h = 0;
    glfwGetWindowSize(window_, &w, &h);
    return {static_cast<uint32_t>(std::max(w, 0)), static_cast<uint32_t>(std::max(h, 0))};
}

float Window::contentScale() const {
    float x = 1.0f, y = 1.0f;
    glfwGetWindowContentScale(window_, &x, &y);
    return std::max(x, y);
}

bool Window::iconified() const {
    return glfwGetWindowAttrib(window_, GLFW_ICONIFIED) == GLFW_TRUE;
}

void Window::toggleFullscreen() {
    if (fullscreen_) {
        glfwSetWindowMonitor(window_, nullptr, windowedX_, windowedY_, windowedW_, windowedH_,
                             GLFW_DONT_CARE);
        fullscreen_ = false;
        return;
    }
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    if (!mode) return;  // nothing to fill
    glfwGetWindowPos(window_, &windowedX_, &windowedY_);
    glfwGetWindowSize(window_, &windowedW_, &windowedH_);
    glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
    fullscreen_ = true;
}

void Window::setTitle(const std::string& title) {
    glfwSetWindowTitle(window_, title.c_str());
}

Surface::Surface(VkInstance instance, const Window& window) {
    VkSurfaceKHR surface;
    const VkResult result = glfwCreateWindowSurface(instance, window.handle(), nullptr, &surface);
    if (result != VK_SUCCESS)
        throw NoWindowError(
            std::string("no Vulkan surface for the window (glfwCreateWindowSurface: ") +
            vk::resultName(result) + ")");
    surface_ = vk::UniqueSurface(instance, surface);
}

}  // namespace crystals
