#include "render/offscreen_frames.hpp"

#include "vk/commands.hpp"

namespace crystals {
namespace {

// The final image to the host's reads, in the layout they need. As for the copy out
// (vk::kRenderedToTransferSrc): every pass that may write it last (scene, post chain, overlay)
// makes its writes available to transfers when it ends, which this barrier chains to the host.
constexpr vk::ImageTransition kRenderedToHostRead{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                                  VK_IMAGE_LAYOUT_GENERAL,
                                                  VK_PIPELINE_STAGE_TRANSFER_BIT,
                                                  VK_PIPELINE_STAGE_HOST_BIT,
                                                  0,
                                                  VK_ACCESS_HOST_READ_BIT};

}  // namespace

OffscreenFrames::OffscreenFrames(const vk::Device& device, VkExtent2D extent)
    : device_(&device),
      extent_(extent),
      pixels_(kFramesInFlight),
      buffers_(kFramesInFlight),
      ring_(device) {}

uint32_t OffscreenFrames::submit(Renderer& renderer, const FrameState& state, bool readback) {
    const Frame frame = ring_.begin();
    const vk::Image& image = renderer.record(frame, state);
    const size_t bytes = size_t(extent_.width) * extent_.height * 4;
    VkImageLayout left = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    if (readback && image.mapped) {
        vk::transitionImage(frame.cmd, image.image, VK_IMAGE_ASPECT_COLOR_BIT, kRenderedToHostRead);
        pixels_[frame.slot] = {image.mapped, bytes};
        left = VK_IMAGE_LAYOUT_GENERAL;
    } else if (readback) {
        vk::Buffer& buffer = buffers_[frame.slot];
        if (!buffer.buffer)  // the slot's previous frame was waited for (ring_.begin)
            buffer = vk::createBuffer(*device_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                      vk::HostAccess::Read);
        vk::transitionImage(frame.cmd, image.image, VK_IMAGE_ASPECT_COLOR_BIT,
                            vk::kRenderedToTransferSrc);
        vk::copyImageToHost(frame.cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, extent_,
                            buffer.buffer);
        pixels_[frame.slot] = {static_cast<const uint8_t*>(buffer.mapped), bytes};
        left = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    }
    renderer.endFrame(frame.cmd, frame.slot, image, left);
    return ring_.submit();
}

std::span<const uint8_t> OffscreenFrames::wait(uint32_t slot) {
    ring_.wait(slot);
    return pixels_.at(slot);
}

}  // namespace crystals
