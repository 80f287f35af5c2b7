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

// The two transitions around every upload: whatever was there, for a transfer to write; then
// written, for fragment shaders to sample.
inline constexpr ImageTransition kUndefinedToTransferDst{VK_IMAGE_LAYOUT_UNDEFINED,
                                                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                                         VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
                                                         VK_PIPELINE_STAGE_TRANSFER_BIT,
                                                         0,
                                                         VK_ACCESS_TRANSFER_WRITE_BIT};
// Sampled before, written again (its other texels kept): after earlier fragment shaders.
inline constexpr ImageTransition kShaderReadToTransferDst{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                                          VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                                          VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                                                          VK_PIPELINE_STAGE_TRANSFER_BIT,
                                                          VK_ACCESS_SHADER_READ_BIT,
                                                          VK_ACCESS_TRANSFER_WRITE_BIT};
inline constexpr ImageTransition kTransferDstToShaderRead{
    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
    VK_PIPELINE_STAGE_TRANSFER_BIT,       VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
    VK_ACCESS_TRANSFER_WRITE_BIT,         VK_ACCESS_SHADER_READ_BIT};
// A colour image a render pass wrote and left for sampling, for a transfer to read (a
// read-back, a blit). The pass's external dependency made its writes visible to transfers
// already: the barrier only chains after it.
inline constexpr ImageTransition kRenderedToTransferSrc{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                                        VK_PIPELINE_STAGE_TRANSFER_BIT,
                                                        VK_PIPELINE_STAGE_TRANSFER_BIT,
                                                        0,
                                                        VK_ACCESS_TRANSFER_READ_BIT};

void transitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                     const ImageTransition& t, uint32_t baseMip = 0,
                     uint32_t mipCount = VK_REMAINING_MIP_LEVELS,
                     uint32_t layerCount = VK_REMAINING_ARRAY_LAYERS);

// Copies mip 0 of a colour image (in `layout`) into `buffer`, tightly packed, then makes the
// copy visible to host reads once the submission's fence is waited for.
void copyImageToHost(VkCommandBuffer cmd, VkImage image, VkImageLayout layout, VkExtent2D extent,
                     VkBuffer buffer);

}  // namespace crystals::vk
