// The off-screen images a frame renders into: the scene's colour (multisampled when MSAA is
// on, then resolved) and depth, the sky cache, and the two ping-pong images of the
// post-processing chain.
#pragma once

#include <array>

#include "render/frame_ring.hpp"
#include "vk/memory.hpp"

namespace crystals {

inline constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;

// The colour images that a frame slot renders into: each frame in flight has its own, so that
// the output stage reads one frame's final image while the next frame is drawn. On a CPU
// device they are linear images in the host's memory, read in place (render/offscreen_frames:
// no copy into a buffer); elsewhere the final image is copied out.
struct FrameColors {
    vk::Image scene;  // single-sample scene colour: the resolve target under MSAA
    std::array<vk::Image, 2> post;
};

struct RenderTargets {
    VkExtent2D extent{};
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    vk::Image sceneMsaa;  // only when samples > 1
    vk::Image depth;
    bool depthSampled = false;  // the depth is kept after the scene pass, for depthTexture
    vk::Image depthResolved;    // under MSAA, when depthSampled: the single-sample resolve
    // The sampleable scene depth (when depthSampled): the resolve under MSAA, else depth.
    VkImageView depthView() const {
        return depthResolved.view ? VkImageView(depthResolved.view) : VkImageView(depth.view);
    }
    vk::Image sky;  // without MSAA: the sky cache (render/passes/sky_cache), copied into scene
    std::array<FrameColors, kFramesInFlight> frames;  // by frame slot
};

// `sampled`: the format must also be sampleable (an effect reads depthTexture).
VkFormat chooseDepthFormat(const vk::Device& device, bool sampled = false);
RenderTargets createTargets(const vk::Device& device, VkExtent2D extent,
                            VkSampleCountFlagBits samples, VkFormat depthFormat,
                            bool sampleDepth = false);

}  // namespace crystals
