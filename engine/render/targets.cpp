#include "render/targets.hpp"

#include "core/error.hpp"
#include "vk/huge_pages.hpp"

namespace crystals {

VkFormat chooseDepthFormat(const vk::Device& device, bool sampled) {
    const VkFormatFeatureFlags needed =
        VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT |
        (sampled ? VkFormatFeatureFlags(VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT)
                 : VkFormatFeatureFlags(0));
    for (VkFormat format :
         {VK_FORMAT_D32_SFLOAT, VK_FORMAT_X8_D24_UNORM_PACK32, VK_FORMAT_D16_UNORM}) {
        VkFormatProperties props;
        vkGetPhysicalDeviceFormatProperties(device.physical(), format, &props);
        if ((props.optimalTilingFeatures & needed) == needed) return format;
    }
    throw Error(std::string(device.properties().deviceName) + " offers no depth format" +
                (sampled ? " that shaders can sample (needed by depthTexture)" : ""));
}

namespace {

// Whether the frames' colour images can be linear images that the host reads: where the
// device's memory is the host's (a CPU device) and the format allows linear images with these
// uses and size.
bool colorsReadInPlace(const vk::Device& device, VkExtent2D extent, VkImageUsageFlags usage) {
    if (!vk::memoryIsProcessMemory(device)) return false;
    VkImageFormatProperties props;
    if (vkGetPhysicalDeviceImageFormatProperties(device.physical(), kColorFormat, VK_IMAGE_TYPE_2D,
                                                 VK_IMAGE_TILING_LINEAR, usage, 0,
                                                 &props) != VK_SUCCESS)
        return false;
    return extent.width <= props.maxExtent.width && extent.height <= props.maxExtent.height;
}

// A frame's colour image; read in place (`inPlace`, colorsReadInPlace) only when its rows
// follow each other without padding, as the readers of a frame's pixels take them (else an
// optimal image, copied out).
vk::Image createFrameColor(const vk::Device& device, VkExtent2D extent, VkImageUsageFlags usage,
                           bool inPlace) {
    if (inPlace) {
        vk::Image image = vk::createImage(
            device, {.format = kColorFormat, .extent = extent, .usage = usage, .hostRead = true});
        if (image.rowPitch == VkDeviceSize(extent.width) * 4) return image;
    }
    return vk::createImage(device, {kColorFormat, extent, usage});
}

}  // namespace

RenderTargets createTargets(const vk::Device& device, VkExtent2D extent,
                            VkSampleCountFlagBits samples, VkFormat depthFormat, bool sampleDepth) {
    RenderTargets t;
    t.extent = extent;
    t.samples = samples;
    t.depthFormat = depthFormat;
    const VkImageUsageFlags colorUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                         VK_IMAGE_USAGE_SAMPLED_BIT |
                                         VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    if (samples != VK_SAMPLE_COUNT_1_BIT)
        t.sceneMsaa = vk::createImage(
            device, {kColorFormat, extent,
                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
                     VK_IMAGE_ASPECT_COLOR_BIT, samples});
    t.depthSampled = sampleDepth;
    const bool msaa = samples != VK_SAMPLE_COUNT_1_BIT;
    const VkImageUsageFlags sampled =
        sampleDepth && !msaa ? VkImageUsageFlags(VK_IMAGE_USAGE_SAMPLED_BIT) : VkImageUsageFlags(0);
    // Never stored unless sampled (the scene pass's storeOp): transient, which a tile-based GPU
    // need not back with memory.
    const VkImageUsageFlags transient =
        sampled ? VkImageUsageFlags(0) : VkImageUsageFlags(VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT);
    t.depth =
        vk::createImage(device, {depthFormat, extent,
                                 VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | sampled | transient,
                                 VK_IMAGE_ASPECT_DEPTH_BIT, samples});
    if (sampleDepth && msaa)
        t.depthResolved = vk::createImage(
            device, {depthFormat, extent,
                     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                     VK_IMAGE_ASPECT_DEPTH_BIT});
    // Without MSAA the cached sky is copied into the scene colour, then the crystals drawn over it.
    const VkImageUsageFlags sceneUsage =
        colorUsage |
        (msaa ? VkImageUsageFlags(0) : VkImageUsageFlags(VK_IMAGE_USAGE_TRANSFER_DST_BIT));
    if (!msaa)
        t.sky = vk::createImage(
            device, {kColorFormat, extent,
                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    const bool sceneInPlace = colorsReadInPlace(device, extent, sceneUsage);
    const bool postInPlace = colorsReadInPlace(device, extent, colorUsage);
    for (FrameColors& colors : t.frames) {
        colors.scene = createFrameColor(device, extent, sceneUsage, sceneInPlace);
        for (vk::Image& image : colors.post)
            image = createFrameColor(device, extent, colorUsage, postInPlace);
    }
    return t;
}

}  // namespace crystals
