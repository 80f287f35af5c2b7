// Samplers: every one the engine uses clamps to the edge, as the original's textures did; they
// differ by filter and mip levels only.
#pragma once

#include "vk/device.hpp"
#include "vk/handle.hpp"

namespace crystals::vk {

// `maxLod` 0 samples the first level only.
UniqueSampler createClampedSampler(const Device& device, VkFilter filter,
                                   VkSamplerMipmapMode mipmapMode, float maxLod);

}  // namespace crystals::vk
