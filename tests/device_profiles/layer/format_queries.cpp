// Format properties as the emulated device reports them, and what an image's usage needs of
// its format (also checked when an image is created: format_rules.hpp).
#include <algorithm>

#include "format_rules.hpp"
#include "layer_calls.hpp"

namespace device_profile {

VkFormatProperties emulatedFormat(VkPhysicalDevice physical, VkFormat format) {
    VkFormatProperties real{};
    instanceNext(key(physical)).GetPhysicalDeviceFormatProperties(physical, format, &real);
    const auto& formats = profile().formats;
    if (formats.empty()) return real;
    const auto found = formats.find(format);
    if (found == formats.end()) return {};
    return {real.linearTilingFeatures & found->second.linearTilingFeatures,
            real.optimalTilingFeatures & found->second.optimalTilingFeatures,
            real.bufferFeatures & found->second.bufferFeatures};
}

const char* missingUsageFeature(VkFormatFeatureFlags features, VkImageUsageFlags usage) {
    struct Need {
        VkImageUsageFlagBits usage;
        VkFormatFeatureFlags feature;
        const char* name;
    };
    static const Need needs[] = {
        {VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_FORMAT_FEATURE_TRANSFER_SRC_BIT,
         "TRANSFER_SRC usage needs FORMAT_FEATURE_TRANSFER_SRC"},
        {VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_FORMAT_FEATURE_TRANSFER_DST_BIT,
         "TRANSFER_DST usage needs FORMAT_FEATURE_TRANSFER_DST"},
        {VK_IMAGE_USAGE_SAMPLED_BIT, VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT,
         "SAMPLED usage needs FORMAT_FEATURE_SAMPLED_IMAGE"},
        {VK_IMAGE_USAGE_STORAGE_BIT, VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT,
         "STORAGE usage needs FORMAT_FEATURE_STORAGE_IMAGE"},
        {VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT,
         "COLOR_ATTACHMENT usage needs FORMAT_FEATURE_COLOR_ATTACHMENT"},
        {VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
         VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT,
         "DEPTH_STENCIL_ATTACHMENT usage needs FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT"},
    };
    for (const Need& n : needs)
        if ((usage & n.usage) && !(features & n.feature)) return n.name;
    return nullptr;
}

VkSampleCountFlags allowedSamples(const VkPhysicalDeviceLimits& l, VkFormat format,
                                  VkImageUsageFlags usage) {
    const bool depth =
        format == VK_FORMAT_D16_UNORM || format == VK_FORMAT_D32_SFLOAT ||
        format == VK_FORMAT_X8_D24_UNORM_PACK32 || format == VK_FORMAT_D24_UNORM_S8_UINT ||
        format == VK_FORMAT_D32_SFLOAT_S8_UINT || format == VK_FORMAT_D16_UNORM_S8_UINT;
    VkSampleCountFlags allowed = ~0u;
    if (usage & VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT) allowed &= l.framebufferColorSampleCounts;
    if (usage & VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT)
        allowed &= l.framebufferDepthSampleCounts;
    if (usage & VK_IMAGE_USAGE_SAMPLED_BIT)
        allowed &= depth ? l.sampledImageDepthSampleCounts : l.sampledImageColorSampleCounts;
    if (usage & VK_IMAGE_USAGE_STORAGE_BIT) allowed &= l.storageImageSampleCounts;
    return allowed;
}

void GetPhysicalDeviceFormatProperties(VkPhysicalDevice physical, VkFormat format,
                                       VkFormatProperties* out) {
    if (!emulates(physical))
        return instanceNext(key(physical)).GetPhysicalDeviceFormatProperties(physical, format, out);
    *out = emulatedFormat(physical, format);
}

void GetPhysicalDeviceFormatProperties2(VkPhysicalDevice physical, VkFormat format,
                                        VkFormatProperties2* out) {
    instanceNext(key(physical)).GetPhysicalDeviceFormatProperties2(physical, format, out);
    if (emulates(physical)) out->formatProperties = emulatedFormat(physical, format);
}

namespace {

// VK_SUCCESS when the emulated device supports the combination; then trims `p` to it.
VkResult emulatedImageFormat(VkPhysicalDevice physical, VkFormat format, VkImageTiling tiling,
                             VkImageUsageFlags usage, VkImageFormatProperties& p) {
    const VkFormatProperties f = emulatedFormat(physical, format);
    const VkFormatFeatureFlags features =
        tiling == VK_IMAGE_TILING_LINEAR ? f.linearTilingFeatures : f.optimalTilingFeatures;
    if (features == 0 || missingUsageFeature(features, usage)) return VK_ERROR_FORMAT_NOT_SUPPORTED;
    const VkPhysicalDeviceLimits l = emulatedLimits(physical);
    p.sampleCounts &= tiling == VK_IMAGE_TILING_OPTIMAL ? allowedSamples(l, format, usage)
                                                        : VkSampleCountFlags(VK_SAMPLE_COUNT_1_BIT);
    p.maxExtent.width = std::min(p.maxExtent.width, l.maxImageDimension2D);
    p.maxExtent.height = std::min(p.maxExtent.height, l.maxImageDimension2D);
    p.maxArrayLayers = std::min(p.maxArrayLayers, l.maxImageArrayLayers);
    return VK_SUCCESS;
}

}  // namespace

VkResult GetPhysicalDeviceImageFormatProperties(VkPhysicalDevice physical, VkFormat format,
                                                VkImageType type, VkImageTiling tiling,
                                                VkImageUsageFlags usage, VkImageCreateFlags flags,
                                                VkImageFormatProperties* out) {
    const VkResult r = instanceNext(key(physical))
                           .GetPhysicalDeviceImageFormatProperties(physical, format, type, tiling,
                                                                   usage, flags, out);
    if (r != VK_SUCCESS || !emulates(physical)) return r;
    return emulatedImageFormat(physical, format, tiling, usage, *out);
}

VkResult GetPhysicalDeviceImageFormatProperties2(VkPhysicalDevice physical,
                                                 const VkPhysicalDeviceImageFormatInfo2* info,
                                                 VkImageFormatProperties2* out) {
    const VkResult r =
        instanceNext(key(physical)).GetPhysicalDeviceImageFormatProperties2(physical, info, out);
    if (r != VK_SUCCESS || !emulates(physical)) return r;
    return emulatedImageFormat(physical, info->format, info->tiling, info->usage,
                               out->imageFormatProperties);
}

}  // namespace device_profile
