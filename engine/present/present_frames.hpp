// The window's output stage: two frames in flight (render/frame_ring.hpp), each slot with its
// acquire semaphore, and one render-finished semaphore per swapchain image (an image's semaphore is
// free again once that image is acquired again). The renderer's final image is blitted to the
// swapchain image with Y reversed (images hold rows bottom-up, as in GL; see
// gl_conventions.hpp) and the channel order converted, then presented. A screenshot reads back
// the presented image itself.
#pragma once

#include <vector>

#include "core/non_copyable.hpp"
#include "render/frame_ring.hpp"
#include "render/renderer.hpp"
#include "render/screenshot_pixels.hpp"
#include "vk/memory.hpp"
#include "vk/swapchain.hpp"

namespace crystals {

class PresentFrames : NonMovable {
  public:
    // `swapchain` is made already (recreate() succeeded once). Destroyed, it waits for the
    // frames still in flight.
    PresentFrames(const vk::Device& device, vk::Swapchain& swapchain);

    enum class Status {
        Presented,
        Stale,     // presented, but the swapchain no longer fits the surface (SUBOPTIMAL)
        OutOfDate  // nothing presented: recreate the swapchain and draw again
    };
    // Waits for the slot's previous frame, records and submits this one, presents it. With
    // `shot`, waits for the frame and fills `shot` with the pixels presented.
    Status draw(Renderer& renderer, const FrameState& state, Screenshot* shot);
    // Waits for the frames in flight, then recreates the swapchain for `framebuffer` (see
    // vk::Swapchain::recreate) with one semaphore per new image. False, the old swapchain
    // kept, while the window is minimised.
    bool recreate(VkExtent2D framebuffer);

  private:
    struct Acquired {
        VkResult result;  // VK_SUCCESS, VK_SUBOPTIMAL_KHR or VK_ERROR_OUT_OF_DATE_KHR
        uint32_t image = 0;
    };
    Acquired acquire(VkSemaphore signalled) const;
    void recordBlit(VkCommandBuffer cmd, VkImage image, VkImage target) const;
    bool recordScreenshot(VkCommandBuffer cmd, VkImage image, VkImage target);
    void recordReadback(VkCommandBuffer cmd, VkImage source, VkImageLayout layout);
    void recordPresentable(VkCommandBuffer cmd, VkImage target, bool readBack) const;
    VkResult present(VkSemaphore rendered, uint32_t image) const;
    Screenshot screenshot(bool fromSwapchain) const;
    void makeRenderedSemaphores();

    const vk::Device* device_;
    vk::Swapchain* swapchain_;
    std::vector<vk::UniqueSemaphore> acquired_;  // per slot of the ring
    std::vector<vk::UniqueSemaphore> rendered_;  // per swapchain image
    vk::Buffer readback_;                        // grown on demand, for screenshots
    FrameRing ring_;  // last: destroyed first, it waits for the frames using the above
};

}  // namespace crystals
