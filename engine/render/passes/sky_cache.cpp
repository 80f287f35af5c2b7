#include "render/passes/sky_cache.hpp"

#include <algorithm>

#include "vk/commands.hpp"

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

void prepareSceneForSkyCopy(VkCommandBuffer cmd, const RenderTargets& targets, uint32_t slot) {
    const VkImage scene = targets.frames.at(slot).scene.image;
    // The previous frames' reads of the scene colour (post chain, read-back) and writes of it
    // (scene pass, overlay, this copy) come first.
    constexpr vk::ImageTransition kSceneToCopyDst{
        VK_IMAGE_LAYOUT_UNDEFINED,
        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
        VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT |
            VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
        VK_PIPELINE_STAGE_TRANSFER_BIT,
        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT,
        VK_ACCESS_TRANSFER_WRITE_BIT};
    vk::transitionImage(cmd, scene, VK_IMAGE_ASPECT_COLOR_BIT, kSceneToCopyDst, 0, 1, 1);
}

void copyCachedSky(VkCommandBuffer cmd, const RenderTargets& targets, uint32_t slot) {
    prepareSceneForSkyCopy(cmd, targets, slot);
    const VkImage scene = targets.frames.at(slot).scene.image;
    VkImageCopy region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.dstSubresource = region.srcSubresource;
    region.extent = {targets.extent.width, targets.extent.height, 1};
    vkCmdCopyImage(cmd, targets.sky.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, scene,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
}

}  // namespace crystals
