#include "render/present.hpp"

#include <utility>

#include "render/gl_conventions.hpp"
#include "vk/check.hpp"
#include "vk/sync.hpp"

namespace crystals {

PresentFrames::PresentFrames(const vk::Device& device, const vk::Swapchain& swapchain)
    : device_(&device),
      swapchain_(&swapchain),
      pool_(device, VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT) {
    for (auto& slot : slots_) {
        slot.cmd = pool_.allocate();
        slot.done = vk::createFence(device, true);
        slot.acquired = vk::createSemaphore(device);
    }
    swapchainChanged();
}

PresentFrames::~PresentFrames() {
    // Nothing may be destroyed while the GPU still runs a frame. A destructor must not throw:
    // a failed wait is logged.
    VK_CHECK_LOG(device_->log(), vkDeviceWaitIdle(*device_));
}

void PresentFrames::swapchainChanged() {
    rendered_.clear();
    for (size_t i = 0; i < swapchain_->images().size(); ++i)
        rendered_.push_back(vk::createSemaphore(*device_));
}

void PresentFrames::recordReadback(VkCommandBuffer cmd, VkImage source, VkImageLayout layout,
                                   VkExtent2D extent) {
    const VkDeviceSize bytes = VkDeviceSize(extent.width) * extent.height * 4;
    if (readback_.size < bytes)  // the only frame using it was waited for
        readback_ = vk::createBuffer(*device_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                     vk::HostAccess::Read);
    vk::copyImageToHost(cmd, source, layout, extent, readback_.buffer);
}

PresentFrames::Status PresentFrames::draw(Renderer& renderer, const FrameState& state,
                                          Screenshot* shot) {
    const uint32_t slotIndex = next_;
    Slot& s = slots_[slotIndex];
    VkFence fence = s.done;
    VK_CHECK(vkWaitForFences(*device_, 1, &fence, VK_TRUE, UINT64_MAX));

    uint32_t imageIndex = 0;
    const VkResult acquired = vkAcquireNextImageKHR(*device_, swapchain_->get(), UINT64_MAX,
                                                    s.acquired, VK_NULL_HANDLE, &imageIndex);
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) return Status::OutOfDate;  // semaphore unsignalled
    // SUBOPTIMAL: draw, then recreate.
    if (acquired != VK_SUCCESS && acquired != VK_SUBOPTIMAL_KHR)
        vk::throwResult("vkAcquireNextImageKHR", acquired, __FILE__, __LINE__);
    next_ = (next_ + 1) % kFramesInFlight;

    VK_CHECK(vkResetFences(*device_, 1, &fence));
    VK_CHECK(vkResetCommandBuffer(s.cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(s.cmd, &begin));

    const vk::Image& image = renderer.record(s.cmd, slotIndex, state);
    const VkImage target = swapchain_->images()[imageIndex];
    const VkExtent2D extent = swapchain_->extent();

    // Output: the final image blitted onto the swapchain image, rows reversed (bottom-up to
    // top-down) and channels reordered by the blit's format conversion. The render pass's
    // external dependency already made the final image's writes visible to transfers.
    vk::transitionImage(s.cmd, image.image, VK_IMAGE_ASPECT_COLOR_BIT,
                        {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                         VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, 0, VK_ACCESS_TRANSFER_READ_BIT});
    // The acquire semaphore is waited at the transfer stage: this barrier chains after it.
    vk::transitionImage(s.cmd, target, VK_IMAGE_ASPECT_COLOR_BIT,
                        {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0,
                         VK_ACCESS_TRANSFER_WRITE_BIT});
    const int32_t w = static_cast<int32_t>(extent.width), h = static_cast<int32_t>(extent.height);
    VkImageBlit blit{};
    blit.srcSubresource = blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    blit.srcOffsets[0] = {0, 0, 0};
    blit.srcOffsets[1] = {w, h, 1};
    static_assert(gl::kImagesBottomUp, "the presentation flips rows because images are GL-ordered");
    blit.dstOffsets[0] = {0, h, 0};
    blit.dstOffsets[1] = {w, 0, 1};
    vkCmdBlitImage(s.cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);

    // Screenshot: the presented image itself where it can be copied, else the renderer's.
    VkImageLayout targetLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    VkAccessFlags targetAccess = VK_ACCESS_TRANSFER_WRITE_BIT;
    const bool fromSwapchain = shot && swapchain_->readable();
    if (fromSwapchain) {
        vk::transitionImage(
            s.cmd, target, VK_IMAGE_ASPECT_COLOR_BIT,
            {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
             VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
             VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT});
        recordReadback(s.cmd, target, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, extent);
        targetLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        targetAccess = 0;  // reads need no availability
    } else if (shot) {
        recordReadback(s.cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, extent);
    }
    // The semaphore signal that follows makes the blit's writes visible to the presentation.
    vk::transitionImage(
        s.cmd, target, VK_IMAGE_ASPECT_COLOR_BIT,
        {targetLayout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_TRANSFER_BIT,
         VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, targetAccess, 0});
    VK_CHECK(vkEndCommandBuffer(s.cmd));

    VkSemaphore wait = s.acquired;
    VkSemaphore signal = rendered_[imageIndex];
    const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_TRANSFER_BIT;
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.waitSemaphoreCount = 1;
    submit.pWaitSemaphores = &wait;
    submit.pWaitDstStageMask = &waitStage;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &s.cmd;
    submit.signalSemaphoreCount = 1;
    submit.pSignalSemaphores = &signal;
    VK_CHECK(vkQueueSubmit(device_->queue(), 1, &submit, fence));

    VkSwapchainKHR swapchain = swapchain_->get();
    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &signal;
    present.swapchainCount = 1;
    present.pSwapchains = &swapchain;
    present.pImageIndices = &imageIndex;
    const VkResult presented = vkQueuePresentKHR(device_->queue(), &present);

    if (shot) {
        VK_CHECK(vkWaitForFences(*device_, 1, &fence, VK_TRUE, UINT64_MAX));
        shot->width = extent.width;
        shot->height = extent.height;
        const auto* bytes = static_cast<const uint8_t*>(readback_.mapped);
        const size_t rowBytes = size_t(extent.width) * 4;
        shot->rgba.resize(rowBytes * extent.height);
        const bool bgra = fromSwapchain && swapchain_->format() == VK_FORMAT_B8G8R8A8_UNORM;
        for (uint32_t y = 0; y < extent.height; ++y) {
            // The swapchain image is top-down already; the renderer's image is bottom-up.
            const uint32_t row = fromSwapchain ? y : extent.height - 1 - y;
            const uint8_t* src = bytes + size_t(row) * rowBytes;
            uint8_t* dst = shot->rgba.data() + size_t(y) * rowBytes;
            for (size_t x = 0; x < rowBytes; x += 4) {
                dst[x + 0] = src[x + (bgra ? 2 : 0)];
                dst[x + 1] = src[x + 1];
                dst[x + 2] = src[x + (bgra ? 0 : 2)];
                dst[x + 3] = src[x + 3];
            }
        }
    }
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR ||
        acquired == VK_SUBOPTIMAL_KHR)
        return Status::Stale;
    if (presented != VK_SUCCESS)
        vk::throwResult("vkQueuePresentKHR", presented, __FILE__, __LINE__);
    return Status::Presented;
}

}  // namespace crystals
