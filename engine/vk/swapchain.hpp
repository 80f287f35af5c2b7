// The window's swapchain: a *_UNORM format in the sRGB non-linear colour space, so the window
// shows exactly the bytes of the headless PNG (the renderer writes R8G8B8A8_UNORM without sRGB
// conversion, as the GL original did); FIFO, or MAILBOX/IMMEDIATE with vsync off. Images are
// blit targets (TRANSFER_DST), and copy sources too where offered, for screenshots.
#pragma once

#include <string>
#include <vector>

#include "vk/device.hpp"
#include "vk/handle.hpp"

namespace crystals::vk {

class Swapchain {
  public:
    // Chooses format and present mode; creates nothing until recreate(). Throws when images of
    // `blitSource` (what is presented) cannot be blitted to the chosen format.
    Swapchain(const Device& device, VkSurfaceKHR surface, bool vsync, VkFormat blitSource);

    // (Re)creates the swapchain for a framebuffer of `framebuffer` pixels (the surface's own
    // extent wins where it has one); the device must be idle. Returns false, keeping the old
    // one, when the surface is 0x0 (a minimised window).
    bool recreate(VkExtent2D framebuffer);

    VkSwapchainKHR get() const { return swapchain_; }
    VkFormat format() const { return format_.format; }
    VkExtent2D extent() const { return extent_; }
    VkPresentModeKHR presentMode() const { return presentMode_; }
    // With vsync off and neither MAILBOX nor IMMEDIATE offered, why it is FIFO; else empty.
    const std::string& presentModeFallback() const { return fallback_; }
    // Format, colour space and present mode: "B8G8R8A8_UNORM, sRGB non-linear, MAILBOX".
    std::string describe() const;
    const std::vector<VkImage>& images() const { return images_; }
    // Whether the images can be copied from (screenshots of what is presented).
    bool readable() const { return readable_; }

  private:
    const Device* device_;
    VkSurfaceKHR surface_;
    VkSurfaceFormatKHR format_{};
    VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
    std::string fallback_;
    VkExtent2D extent_{};
    bool readable_ = false;
    UniqueSwapchain swapchain_;
    std::vector<VkImage> images_;
};

const char* formatName(VkFormat format);  // the two swapchain formats crystals uses
const char* presentModeName(VkPresentModeKHR mode);

}  // namespace crystals::vk
