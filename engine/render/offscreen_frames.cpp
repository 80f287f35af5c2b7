#include "render/offscreen_frames.hpp"

#include "vk/commands.hpp"

namespace crystals {

OffscreenFrames::OffscreenFrames(const vk::Device& device, VkExtent2D extent)
    : extent_(extent), ring_(device) {
    for (uint32_t i = 0; i < kFramesInFlight; ++i)
        pixels_.push_back(vk::createBuffer(device, VkDeviceSize(extent.width) * extent.height * 4,
                                           VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Read));
}

uint32_t OffscreenFrames::submit(Renderer& renderer, const FrameState& state, bool readback) {
    const Frame frame = ring_.begin();
    const vk::Image& image = renderer.record(frame, state);

    // Output: the final image copied into the slot's host buffer.
    if (readback) {
        vk::transitionImage(frame.cmd, image.image, VK_IMAGE_ASPECT_COLOR_BIT,
                            vk::kRenderedToTransferSrc);
        vk::copyImageToHost(frame.cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, extent_,
                            pixels_[frame.slot].buffer);
    }
    return ring_.submit();
}

std::span<const uint8_t> OffscreenFrames::wait(uint32_t slot) {
    ring_.wait(slot);
    const vk::Buffer& pixels = pixels_[slot];
    return {static_cast<const uint8_t*>(pixels.mapped), static_cast<size_t>(pixels.size)};
}

}  // namespace crystals
