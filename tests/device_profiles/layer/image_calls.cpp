// Images on the emulated device: a usage its format's features do not allow, a sample count
// its limits do not allow, an extent above maxImageDimension2D and a blit its formats cannot do
// are refused; image views and samplers keep to the portability subset.
#include "format_rules.hpp"
#include "layer_calls.hpp"

namespace device_profile {
namespace {

std::string formatText(VkFormat f) {
    return "format " + std::to_string(int(f));
}

bool checkImage(const DeviceState& d, const VkImageCreateInfo& info) {
    const VkFormatProperties f = emulatedFormat(d.physical, info.format);
    const VkFormatFeatureFlags features =
        info.tiling == VK_IMAGE_TILING_LINEAR ? f.linearTilingFeatures : f.optimalTilingFeatures;
    if (const char* rule = missingUsageFeature(features, info.usage)) {
        reject("vkCreateImage", formatText(info.format) + ": " + rule);
        return false;
    }
    const VkPhysicalDeviceLimits l = emulatedLimits(d.physical);
    if (!(allowedSamples(l, info.format, info.usage) & info.samples)) {
        reject("vkCreateImage", std::to_string(int(info.samples)) +
                                    " samples are above the limits (framebuffer and sampled "
                                    "image sample counts) for this usage");
        return false;
    }
    if (info.extent.width > l.maxImageDimension2D || info.extent.height > l.maxImageDimension2D) {
        reject("vkCreateImage", "extent " + std::to_string(info.extent.width) + "x" +
                                    std::to_string(info.extent.height) +
                                    " is above maxImageDimension2D " +
                                    std::to_string(l.maxImageDimension2D));
        return false;
    }
    return true;
}

bool identity(VkComponentSwizzle s, VkComponentSwizzle self) {
    return s == VK_COMPONENT_SWIZZLE_IDENTITY || s == self;
}

}  // namespace

VkResult CreateImage(VkDevice device, const VkImageCreateInfo* info,
                     const VkAllocationCallbacks* allocator, VkImage* image) {
    DeviceState& d = deviceState(key(device));
    if (d.emulated && !checkImage(d, *info)) return VK_ERROR_FORMAT_NOT_SUPPORTED;
    VkImageCreateInfo real = *info;
    if (d.emulated) real.sharingMode = VK_SHARING_MODE_EXCLUSIVE;  // lavapipe has one family
    const VkResult r = d.next.CreateImage(device, &real, allocator, image);
    if (r == VK_SUCCESS && d.emulated) {
        std::lock_guard lock(state().mutex);
        d.images[*image] = {info->format, info->tiling};
    }
    return r;
}

void DestroyImage(VkDevice device, VkImage image, const VkAllocationCallbacks* allocator) {
    DeviceState& d = deviceState(key(device));
    if (d.emulated) {
        std::lock_guard lock(state().mutex);
        d.images.erase(image);
    }
    d.next.DestroyImage(device, image, allocator);
}

VkResult CreateImageView(VkDevice device, const VkImageViewCreateInfo* info,
                         const VkAllocationCallbacks* allocator, VkImageView* view) {
    DeviceState& d = deviceState(key(device));
    const VkComponentMapping& c = info->components;
    if (d.emulated && profile().portability.offered &&
        !profile().portability.features.imageViewFormatSwizzle &&
        !(identity(c.r, VK_COMPONENT_SWIZZLE_R) && identity(c.g, VK_COMPONENT_SWIZZLE_G) &&
          identity(c.b, VK_COMPONENT_SWIZZLE_B) && identity(c.a, VK_COMPONENT_SWIZZLE_A))) {
        reject("vkCreateImageView",
               "a swizzle other than identity, and the portability subset has no "
               "imageViewFormatSwizzle");
        return VK_ERROR_FEATURE_NOT_PRESENT;
    }
    return d.next.CreateImageView(device, info, allocator, view);
}

VkResult CreateSampler(VkDevice device, const VkSamplerCreateInfo* info,
                       const VkAllocationCallbacks* allocator, VkSampler* sampler) {
    DeviceState& d = deviceState(key(device));
    if (d.emulated && info->anisotropyEnable && !d.enabledFeatures.samplerAnisotropy) {
        reject("vkCreateSampler", "anisotropyEnable without the samplerAnisotropy feature enabled");
        return VK_ERROR_FEATURE_NOT_PRESENT;
    }
    if (d.emulated && profile().portability.offered &&
        !profile().portability.features.samplerMipLodBias && info->mipLodBias != 0.0f) {
        reject("vkCreateSampler",
               "mipLodBias is not 0 and the portability subset has no "
               "samplerMipLodBias");
        return VK_ERROR_FEATURE_NOT_PRESENT;
    }
    return d.next.CreateSampler(device, info, allocator, sampler);
}

void CmdBlitImage(VkCommandBuffer cmd, VkImage src, VkImageLayout srcLayout, VkImage dst,
                  VkImageLayout dstLayout, uint32_t count, const VkImageBlit* regions,
                  VkFilter filter) {
    DeviceState& d = deviceState(key(cmd));
    if (d.emulated) {
        std::lock_guard lock(state().mutex);
        const auto features = [&](VkImage image) -> VkFormatFeatureFlags {
            const auto found = d.images.find(image);
            if (found == d.images.end()) return ~0u;  // a swapchain image: its surface formats
            const VkFormatProperties f = emulatedFormat(d.physical, found->second.format);
            return found->second.tiling == VK_IMAGE_TILING_LINEAR ? f.linearTilingFeatures
                                                                  : f.optimalTilingFeatures;
        };
        const char* rule = nullptr;
        if (!(features(src) & VK_FORMAT_FEATURE_BLIT_SRC_BIT))
            rule = "the source format lacks FORMAT_FEATURE_BLIT_SRC";
        else if (!(features(dst) & VK_FORMAT_FEATURE_BLIT_DST_BIT))
            rule = "the destination format lacks FORMAT_FEATURE_BLIT_DST";
        else if (filter == VK_FILTER_LINEAR &&
                 !(features(src) & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT))
            rule = "a linear filter on a format without FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR";
        if (rule) return reject("vkCmdBlitImage", rule);  // not recorded
    }
    d.next.CmdBlitImage(cmd, src, srcLayout, dst, dstLayout, count, regions, filter);
}

}  // namespace device_profile
