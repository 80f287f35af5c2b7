#include "render/readback.hpp"

#include "vk/check.hpp"
#include "vk/sync.hpp"

namespace crystals {

OffscreenFrames::OffscreenFrames(const vk::Device& device, VkExtent2D extent)
    : device_(&device),
      extent_(extent),
      pool_(device, VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT) {
    for (auto& slot : slots_) {
        slot.cmd = pool_.allocate();
        slot.done = vk::createFence(device, true);
        slot.pixels = vk::createBuffer(device, VkDeviceSize(extent.width) * extent.height * 4,
                                       VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Read);
    }
}

OffscreenFrames::~OffscreenFrames() {
    // Nothing may be destroyed while the GPU still runs a frame. A destructor must not throw:
    // a failed wait is logged.
    VK_CHECK_LOG(device_->log(), vkDeviceWaitIdle(*device_));
}

void OffscreenFrames::submit(uint32_t slot, Renderer& renderer, const FrameState& state,
                             bool readback) {
    Slot& s = slots_[slot];
    VkFence fence = s.done;
    VK_CHECK(vkWaitForFences(*device_, 1, &fence, VK_TRUE, UINT64_MAX));
    VK_CHECK(vkResetFences(*device_, 1, &fence));
    VK_CHECK(vkResetCommandBuffer(s.cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(s.cmd, &begin));

    const vk::Image& image = renderer.record(s.cmd, slot, state);

    // Output: the final image copied into the slot's host buffer. The render pass's external
    // dependency already made its writes visible to transfers: this barrier chains after it.
    if (readback) {
        vk::transitionImage(s.cmd, image.image, VK_IMAGE_ASPECT_COLOR_BIT,
                            {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                             VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                             VK_PIPELINE_STAGE_TRANSFER_BIT, 0, VK_ACCESS_TRANSFER_READ_BIT});
        vk::copyImageToHost(s.cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, extent_,
                            s.pixels.buffer);
    }
    VK_CHECK(vkEndCommandBuffer(s.cmd));
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &s.cmd;
    VK_CHECK(vkQueueSubmit(device_->queue(), 1, &submit, fence));
}

std::span<const uint8_t> OffscreenFrames::wait(uint32_t slot) {
    Slot& s = slots_[slot];
    VkFence fence = s.done;
    VK_CHECK(vkWaitForFences(*device_, 1, &fence, VK_TRUE, UINT64_MAX));
    return {static_cast<const uint8_t*>(s.pixels.mapped), static_cast<size_t>(s.pixels.size)};
}

}  // namespace crystals
