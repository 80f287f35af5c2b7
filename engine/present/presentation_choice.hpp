// How the window's frames reach the screen (--present): the Vulkan swapchain, or X11 images
// for a CPU device on an X server without DRI3 (present/x11_image_present.hpp).
#pragma once

#include <string>

#include "cli/options.hpp"

struct GLFWwindow;

namespace crystals {

namespace vk {
struct GpuInfo;
}

// True for X11 images: asked for, or chosen by `auto` for `gpu` and `window`.
bool presentsX11Images(Presentation requested, const vk::GpuInfo& gpu, GLFWwindow* window);
// Why X11 images must use XPutImage rather than MIT-SHM shared memory: "CRYSTALS_X11_SHM=0"
// when that variable is 0, empty when it is 1 or unset (shared memory where the server offers
// it). Throws crystals::Error naming the variable for any other value.
std::string x11PlainBecause();
// "presentation: ..." for the log: which one, and why X11 images.
std::string presentationText(Presentation requested, bool x11Images);

}  // namespace crystals
