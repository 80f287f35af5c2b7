#include "render/passes/host_sky_frames.hpp"

#include <algorithm>
#include <thread>

namespace crystals {
namespace {

// Beyond four bands the crystals, not the sky, hold a frame back.
unsigned skyBands() {
    return std::clamp(std::thread::hardware_concurrency(), 1u, 4u);
}

}  // namespace

HostSkyFrames::HostSkyFrames(const vk::Device& device) : device_(&device), workers_(skyBands()) {}

void HostSkyFrames::drawInto(uint8_t* pixels, const std::vector<CubeLevel>& levels,
                             const HostSkyView& view) {
    const size_t pitch = size_t(view.width) * 4;
    workers_.run(view.height, [&](uint32_t begin, uint32_t end) {
        drawHostSkyRows(levels, view, begin, end, pixels + begin * pitch, pitch);
    });
}

ScenePass::Use HostSkyFrames::record(VkCommandBuffer cmd, SkyCache::Use use,
                                     const RenderTargets& targets, uint32_t slot,
                                     const std::vector<CubeLevel>& levels,
                                     const HostSkyView& view) {
    if (use == SkyCache::Use::Draw) {
        drawInto(targets.frames.at(slot).scene.mapped, levels, view);
        return ScenePass::Use::OverHostSky;
    }
    const VkDeviceSize bytes = VkDeviceSize(view.width) * view.height * 4;
    if (use == SkyCache::Use::Build) {
        if (cache_.size != bytes) {
            cache_ = {};  // given back before its successor is placed
            cache_ = vk::createBuffer(*device_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                      vk::HostAccess::Write);
        }
        drawInto(static_cast<uint8_t*>(cache_.mapped), levels, view);
    }
    prepareSceneForSkyCopy(cmd, targets, slot);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {view.width, view.height, 1};
    vkCmdCopyBufferToImage(cmd, cache_.buffer, targets.frames.at(slot).scene.image,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    return ScenePass::Use::OverCachedSky;
}

}  // namespace crystals
