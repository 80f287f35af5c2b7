// Command pools and buffers, image layout barriers, and one-time submissions for uploads.
#pragma once

#include <functional>

#include "vk/device.hpp"
#include "vk/handle.hpp"

namespace crystals::vk {

class CommandPool {
  public:
    CommandPool(const Device& device, VkCommandPoolCreateFlags flags);
    VkCommandPool get() const { return pool_; }
    VkCommandBuffer allocate();
    // Records with `record`, submits, and waits for the queue to finish the work.
    void submitAndWait(const std::function<void(VkCommandBuffer)>& record);
    const Device& device() const { return *device_; }

  private:
    const Device* device_;
    UniqueCommandPool pool_;
};

struct ImageTransition {
    VkImageLayout from, to;
    VkPipelineStageFlags srcStage, dstStage;
    VkAccessFlags srcAccess, dstAccess;
};

void transitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                     const ImageTransition& t, uint32_t baseMip = 0,
                     uint32_t mipCount = VK_REMAINING_MIP_LEVELS,
                     uint32_t layerCount = VK_REMAINING_ARRAY_LAYERS);

// Copies mip 0 of a colour image (in `layout`) into `buffer`, tightly packed, then makes the
// copy visible to host reads once the submission's fence is waited for.
void copyImageToHost(VkCommandBuffer cmd, VkImage image, VkImageLayout layout, VkExtent2D extent,
                     VkBuffer buffer);

}  // namespace crystals::vk
