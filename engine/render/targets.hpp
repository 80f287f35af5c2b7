// The off-screen images a frame renders into: the scene's colour (multisampled when MSAA is
// on, then resolved) and depth, and the two ping-pong images of the post-processing chain.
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
    vk::Image scene;  // single-sample scene colour: the resolve target under MSAA
    std::array<vk::Image, 2> post;
};

VkFormat chooseDepthFormat(const vk::Device& device);
RenderTargets createTargets(const vk::Device& device, VkExtent2D extent,
                            VkSampleCountFlagBits samples, VkFormat depthFormat);

}  // namespace crystals
