#include "render/passes/sky_cache.hpp"

#include <algorithm>

namespace crystals {

SkyCache::Use SkyCache::next(std::span<const std::byte> key) {
    const auto same = [&](const std::vector<std::byte>& known) {
        return std::equal(key.begin(), key.end(), known.begin(), known.end());
    };
    if (valid_ && same(cached_)) return Use::Reuse;
    if (same(previous_)) {
        cached_ = previous_;
        valid_ = true;
        return Use::Build;
    }
    previous_.assign(key.begin(), key.end());
    return Use::Draw;
}

void SkyCache::invalidate() {
    valid_ = false;
    cached_.clear();
    previous_.clear();
}

void copyCachedSky(VkCommandBuffer cmd, const RenderTargets& targets) {
    // The previous frames' reads of the scene colour (post chain, read-back) and writes of it
    // (scene pass, overlay, this copy) come first.
    VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    barrier.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = targets.scene.image;
    barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdPipelineBarrier(cmd,
                         VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT |
                             VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 1, &barrier);
    VkImageCopy region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.dstSubresource = region.srcSubresource;
    region.extent = {targets.extent.width, targets.extent.height, 1};
    vkCmdCopyImage(cmd, targets.sky.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                   targets.scene.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
}

}  // namespace crystals
