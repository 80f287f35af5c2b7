#include "present/present_frames.hpp"

#include "render/gl_conventions.hpp"
#include "vk/check.hpp"

namespace crystals {

PresentFrames::PresentFrames(const vk::Device& device, vk::Swapchain& swapchain)
    : device_(&device), swapchain_(&swapchain), ring_(device) {
    for (uint32_t i = 0; i < kFramesInFlight; ++i) acquired_.push_back(vk::createSemaphore(device));
    makeRenderedSemaphores();
}

void PresentFrames::makeRenderedSemaphores() {
    rendered_.clear();
    for (size_t i = 0; i < swapchain_->images().size(); ++i)
        rendered_.push_back(vk::createSemaphore(*device_));
}

bool PresentFrames::recreate(VkExtent2D framebuffer) {
    VK_CHECK(vkDeviceWaitIdle(*device_));  // the frames in flight use the old images
    if (!swapchain_->recreate(framebuffer)) return false;
    makeRenderedSemaphores();
    return true;
}

PresentFrames::Status PresentFrames::draw(Renderer& renderer, const FrameState& state,
                                          Screenshot* shot) {
    const uint32_t slot = ring_.nextSlot();
    ring_.wait(slot);  // its acquire semaphore was waited for by its last frame
    const Acquired acquired = acquire(acquired_[slot]);
    if (acquired.result == VK_ERROR_OUT_OF_DATE_KHR) return Status::OutOfDate;

    const Frame frame = ring_.begin();
    const VkCommandBuffer cmd = frame.cmd;
    const vk::Image& finalImage = renderer.record(frame, state);
    const VkImage image = finalImage.image;
    const VkImage target = swapchain_->images()[acquired.image];
    recordBlit(cmd, image, target);
    const bool fromSwapchain = shot && recordScreenshot(cmd, image, target);
    recordPresentable(cmd, target, fromSwapchain);
    renderer.endFrame(cmd, frame.slot, finalImage, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);  // blit
    // The acquire semaphore is waited at the transfer stage: the blit's barriers chain after it.
    VkSemaphore rendered = rendered_[acquired.image];
    ring_.submit({acquired_[slot], VK_PIPELINE_STAGE_TRANSFER_BIT, rendered});
    const VkResult presented = present(rendered, acquired.image);

    if (shot) {
        ring_.wait(slot);
        *shot = screenshot(fromSwapchain);
    }
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR ||
        acquired.result == VK_SUBOPTIMAL_KHR)
        return Status::Stale;
    if (presented != VK_SUCCESS)
        vk::throwResult("vkQueuePresentKHR", presented, __FILE__, __LINE__);
    return Status::Presented;
}

// OUT_OF_DATE leaves the semaphore unsignalled (nothing to draw); SUBOPTIMAL draws, then the
// caller recreates.
PresentFrames::Acquired PresentFrames::acquire(VkSemaphore signalled) const {
    Acquired acquired{};
    acquired.result = vkAcquireNextImageKHR(*device_, swapchain_->get(), UINT64_MAX, signalled,
                                            VK_NULL_HANDLE, &acquired.image);
    if (acquired.result != VK_SUCCESS && acquired.result != VK_SUBOPTIMAL_KHR &&
        acquired.result != VK_ERROR_OUT_OF_DATE_KHR)
        vk::throwResult("vkAcquireNextImageKHR", acquired.result, __FILE__, __LINE__);
    return acquired;
}

// The final image blitted onto the swapchain image, rows reversed (bottom-up to top-down) and
// channels reordered by the blit's format conversion.
void PresentFrames::recordBlit(VkCommandBuffer cmd, VkImage image, VkImage target) const {
    vk::transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, vk::kRenderedToTransferSrc);
    // The acquire semaphore is waited at the transfer stage: this barrier chains after it.
    vk::transitionImage(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT,
                        {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0,
                         VK_ACCESS_TRANSFER_WRITE_BIT});
    const VkExtent2D extent = swapchain_->extent();
    const int32_t w = static_cast<int32_t>(extent.width), h = static_cast<int32_t>(extent.height);
    VkImageBlit blit{};
    blit.srcSubresource = blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    blit.srcOffsets[0] = {0, 0, 0};
    blit.srcOffsets[1] = {w, h, 1};
    static_assert(gl::kImagesBottomUp, "the presentation flips rows because images are GL-ordered");
    blit.dstOffsets[0] = {0, h, 0};
    blit.dstOffsets[1] = {w, 0, 1};
    vkCmdBlitImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
}

// The presented image itself where it can be copied (returns true), else the renderer's.
bool PresentFrames::recordScreenshot(VkCommandBuffer cmd, VkImage image, VkImage target) {
    if (!swapchain_->readable()) {
        recordReadback(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        return false;
    }
    vk::transitionImage(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT,
                        {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT});
    recordReadback(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    return true;
}

void PresentFrames::recordReadback(VkCommandBuffer cmd, VkImage source, VkImageLayout layout) {
    const VkExtent2D extent = swapchain_->extent();
    const VkDeviceSize bytes = VkDeviceSize(extent.width) * extent.height * 4;
    if (readback_.size < bytes)  // the only frame using it was waited for
        readback_ = vk::createBuffer(*device_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                     vk::HostAccess::Read);
    vk::copyImageToHost(cmd, source, layout, extent, readback_.buffer);
}

// The swapchain image to PRESENT_SRC, from the blit's write or, `readBack`, the screenshot's
// copy. The semaphore signal that follows makes the blit's writes visible to the presentation.
void PresentFrames::recordPresentable(VkCommandBuffer cmd, VkImage target, bool readBack) const {
    const VkImageLayout from =
        readBack ? VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL : VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    // Reads need no availability.
    const VkAccessFlags written = readBack ? 0 : VK_ACCESS_TRANSFER_WRITE_BIT;
    vk::transitionImage(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT,
                        {from, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, written, 0});
}

VkResult PresentFrames::present(VkSemaphore rendered, uint32_t image) const {
    VkSwapchainKHR swapchain = swapchain_->get();
    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &rendered;
    present.swapchainCount = 1;
    present.pSwapchains = &swapchain;
    present.pImageIndices = &image;
    return vkQueuePresentKHR(device_->presentQueue(), &present);
}

// The swapchain image is top-down already (and perhaps BGRA); the renderer's is bottom-up.
Screenshot PresentFrames::screenshot(bool fromSwapchain) const {
    const std::span<const uint8_t> pixels(static_cast<const uint8_t*>(readback_.mapped),
                                          static_cast<size_t>(readback_.size));
    const bool bgra = fromSwapchain && swapchain_->format() == VK_FORMAT_B8G8R8A8_UNORM;
    return screenshotOf(pixels, swapchain_->extent(), !fromSwapchain, bgra);
}

}  // namespace crystals
