// The skybox cube map: six faces decoded from PNG, each with a full mip chain made on the CPU,
// uploaded, sampled linearly and clamped to the edge.
#pragma once

#include "vk/commands.hpp"
#include "vk/memory.hpp"

namespace crystals {

class AssetSource;

struct Cubemap {
    vk::Image image;
    vk::UniqueSampler sampler;
};

Cubemap loadCubemap(const vk::Device& device, vk::CommandPool& pool, const AssetSource& assets);

}  // namespace crystals
