// The off-screen images a frame renders into: the scene's colour (multisampled when MSAA is
// on, then resolved) and depth, the sky cache, and the two ping-pong images of the
// post-processing chain.
#pragma once

#include <array>

#include "vk/memory.hpp"

namespace crystals {

inline constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;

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
    vk::Image scene;  // single-sample scene colour: the resolve target under MSAA
    vk::Image sky;    // without MSAA: the sky cache (render/passes/sky_cache), copied into scene
    std::array<vk::Image, 2> post;
};

// `sampled`: the format must also be sampleable (an effect reads depthTexture).
VkFormat chooseDepthFormat(const vk::Device& device, bool sampled = false);
RenderTargets createTargets(const vk::Device& device, VkExtent2D extent,
                            VkSampleCountFlagBits samples, VkFormat depthFormat,
                            bool sampleDepth = false);

}  // namespace crystals
