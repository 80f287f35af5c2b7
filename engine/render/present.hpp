// The window's output stage: two frames in flight, each with its command buffer, fence and
// acquire semaphore, and one render-finished semaphore per swapchain image (an image's
// semaphore is free again once that image is acquired again). The renderer's final image is
// blitted to the swapchain image with Y reversed (images hold rows bottom-up, as in GL; see
// gl_conventions.hpp) and the channel order converted, then presented. A screenshot reads back
// the presented image itself.
#pragma once

#include <array>
#include <vector>

#include "render/renderer.hpp"
#include "vk/commands.hpp"
#include "vk/memory.hpp"
#include "vk/swapchain.hpp"

namespace crystals {

struct Screenshot {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;  // rows top to bottom
};

class PresentFrames {
  public:
    PresentFrames(const vk::Device& device, const vk::Swapchain& swapchain);
    ~PresentFrames();
    PresentFrames(const PresentFrames&) = delete;
    PresentFrames& operator=(const PresentFrames&) = delete;

    enum class Status {
        Presented,
        Stale,     // presented, but the swapchain no longer fits the surface (SUBOPTIMAL)
        OutOfDate  // nothing presented: recreate the swapchain and draw again
    };
    // Waits for the slot's previous frame, records and submits this one, presents it. With
    // `shot`, waits for the frame and fills `shot` with the pixels presented.
    Status draw(Renderer& renderer, const FrameState& state, Screenshot* shot);
    // After the swapchain was recreated (device idle): one semaphore per new image.
    void swapchainChanged();

  private:
    struct Slot {
        VkCommandBuffer cmd;
        vk::UniqueFence done;
        vk::UniqueSemaphore acquired;
    };
    void recordReadback(VkCommandBuffer cmd, VkImage source, VkImageLayout layout,
                        VkExtent2D extent);

    const vk::Device* device_;
    const vk::Swapchain* swapchain_;
    vk::CommandPool pool_;
    std::array<Slot, kFramesInFlight> slots_;
    std::vector<vk::UniqueSemaphore> rendered_;  // per swapchain image
    vk::Buffer readback_;                        // grown on demand, for screenshots
    uint32_t next_ = 0;                          // the slot of the next frame
};

}  // namespace crystals
