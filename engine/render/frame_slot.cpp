#include "render/frame_slot.hpp"

#include "vk/check.hpp"

namespace crystals {

// TRANSIENT: the buffer is recorded anew for every frame.
FrameSlot::FrameSlot(const vk::Device& device)
    : device_(&device),
      pool_(device, VK_COMMAND_POOL_CREATE_TRANSIENT_BIT),
      cmd_(pool_.allocate()),
      done_(vk::createFence(device, true)) {}

void FrameSlot::wait() const {
    VkFence fence = done_;
    VK_CHECK(vkWaitForFences(*device_, 1, &fence, VK_TRUE, UINT64_MAX));
}

VkCommandBuffer FrameSlot::begin() {
    wait();
    VkFence fence = done_;
    VK_CHECK(vkResetFences(*device_, 1, &fence));
    VK_CHECK(vkResetCommandPool(*device_, pool_.get(), 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
    return cmd_;
}

void FrameSlot::submit(const SubmitSemaphores& semaphores) {
    VK_CHECK(vkEndCommandBuffer(cmd_));
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    if (semaphores.wait) {
        submit.waitSemaphoreCount = 1;
        submit.pWaitSemaphores = &semaphores.wait;
        submit.pWaitDstStageMask = &semaphores.stage;
    }
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd_;
    if (semaphores.signal) {
        submit.signalSemaphoreCount = 1;
        submit.pSignalSemaphores = &semaphores.signal;
    }
    VK_CHECK(vkQueueSubmit(device_->queue(), 1, &submit, done_));
}

void waitIdleLogged(const vk::Device& device) noexcept {
    VK_CHECK_LOG(device.log(), vkDeviceWaitIdle(device));
}

}  // namespace crystals
