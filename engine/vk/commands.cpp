#include "vk/commands.hpp"

#include "vk/check.hpp"
#include "vk/sync.hpp"

namespace crystals::vk {

CommandPool::CommandPool(const Device& device, VkCommandPoolCreateFlags flags) : device_(&device) {
    VkCommandPoolCreateInfo info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    info.flags = flags;
    info.queueFamilyIndex = device.queueFamily();
    VkCommandPool pool;
    VK_CHECK(vkCreateCommandPool(device, &info, nullptr, &pool));
    pool_ = UniqueCommandPool(device, pool);
}

VkCommandBuffer CommandPool::allocate() {
    VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    info.commandPool = pool_;
    info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    info.commandBufferCount = 1;
    VkCommandBuffer cmd;
    VK_CHECK(vkAllocateCommandBuffers(*device_, &info, &cmd));
    return cmd;
}

void CommandPool::submitAndWait(const std::function<void(VkCommandBuffer)>& record) {
    VkCommandBuffer cmd = allocate();
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    record(cmd);
    VK_CHECK(vkEndCommandBuffer(cmd));
    UniqueFence fence = createFence(*device_, false);
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    VK_CHECK(vkQueueSubmit(device_->queue(), 1, &submit, fence));
    VkFence f = fence;
    const VkResult waited = vkWaitForFences(*device_, 1, &f, VK_TRUE, UINT64_MAX);
    if (waited != VK_SUCCESS) {
        // The fence and the caller's staging buffers go as the error unwinds: the work that
        // uses them must have ended (on a lost device vkDeviceWaitIdle returns at once).
        (void)vkDeviceWaitIdle(*device_);
        throwResult("vkWaitForFences", waited, __FILE__, __LINE__);
    }
    vkFreeCommandBuffers(*device_, pool_, 1, &cmd);
}

void transitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                     const ImageTransition& t, uint32_t baseMip, uint32_t mipCount,
                     uint32_t layerCount) {
    VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    barrier.srcAccessMask = t.srcAccess;
    barrier.dstAccessMask = t.dstAccess;
    barrier.oldLayout = t.from;
    barrier.newLayout = t.to;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = image;
    barrier.subresourceRange = {aspect, baseMip, mipCount, 0, layerCount};
    vkCmdPipelineBarrier(cmd, t.srcStage, t.dstStage, 0, 0, nullptr, 0, nullptr, 1, &barrier);
}

void copyImageToHost(VkCommandBuffer cmd, VkImage image, VkImageLayout layout, VkExtent2D extent,
                     VkBuffer buffer) {
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, image, layout, buffer, 1, &copy);
    VkBufferMemoryBarrier toHost{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
    toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    toHost.srcQueueFamilyIndex = toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    toHost.buffer = buffer;
    toHost.size = VK_WHOLE_SIZE;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0,
                         nullptr, 1, &toHost, 0, nullptr);
}

}  // namespace crystals::vk
