#include "vk/sampler.hpp"

#include "vk/check.hpp"

namespace crystals::vk {

UniqueSampler createClampedSampler(const Device& device, VkFilter filter,
                                   VkSamplerMipmapMode mipmapMode, float maxLod) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = filter;
    info.minFilter = filter;
    info.mipmapMode = mipmapMode;
    info.addressModeU = info.addressModeV = info.addressModeW =
        VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.maxLod = maxLod;
    VkSampler sampler;
    VK_CHECK(vkCreateSampler(device, &info, nullptr, &sampler));
    return UniqueSampler(device, sampler);
}

}  // namespace crystals::vk
