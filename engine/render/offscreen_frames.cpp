#include "render/offscreen_frames.hpp"

#include "vk/commands.hpp"

namespace crystals {

OffscreenFrames::OffscreenFrames(const vk::Device& device, VkExtent2D extent)
    : device_(&device), extent_(extent) {
    for (uint32_t i = 0; i < kFramesInFlight; ++i)
        slots_.push_back(
            {FrameSlot(device),
             vk::createBuffer(device, VkDeviceSize(extent.width) * extent.height * 4,
                              VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Read)});
}

OffscreenFrames::~OffscreenFrames() {
    waitIdleLogged(*device_);
}

void OffscreenFrames::submit(uint32_t slot, Renderer& renderer, const FrameState& state,
                             bool readback) {
    Slot& s = slots_[slot];
    const VkCommandBuffer cmd = s.frame.begin();
    const vk::Image& image = renderer.record(cmd, slot, state);

    // Output: the final image copied into the slot's host buffer. The render pass's external
    // dependency already made its writes visible to transfers: this barrier chains after it.
    if (readback) {
        vk::transitionImage(cmd, image.image, VK_IMAGE_ASPECT_COLOR_BIT,
                            {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                             VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                             VK_PIPELINE_STAGE_TRANSFER_BIT, 0, VK_ACCESS_TRANSFER_READ_BIT});
        vk::copyImageToHost(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, extent_,
                            s.pixels.buffer);
    }
    s.frame.submit();
}

std::span<const uint8_t> OffscreenFrames::wait(uint32_t slot) {
    Slot& s = slots_[slot];
    s.frame.wait();
    return {static_cast<const uint8_t*>(s.pixels.mapped), static_cast<size_t>(s.pixels.size)};
}

}  // namespace crystals
