// The skybox cube map: six faces decoded from PNG, each with a full mip chain made on the CPU,
// uploaded, sampled linearly and clamped to the edge. On a CPU device it is a linear image in the
// host's memory, which the host sky (render/host_sky) reads in place.
#pragma once

#include <vector>

#include "render/host_sky.hpp"
#include "vk/commands.hpp"
#include "vk/memory.hpp"

namespace crystals {

class AssetSource;

struct Cubemap {
    vk::Image image;
    vk::UniqueSampler sampler;
    VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;  // GENERAL when host-read
    std::vector<CubeLevel> hostLevels;  // where the host reads each level; empty: it cannot
};

Cubemap loadCubemap(const vk::Device& device, vk::CommandPool& pool, const AssetSource& assets);

}  // namespace crystals
