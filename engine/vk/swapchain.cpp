#include "vk/swapchain.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "vk/check.hpp"

namespace crystals::vk {
namespace {

VkSurfaceFormatKHR chooseFormat(const Device& device, VkSurfaceKHR surface) {
    uint32_t count = 0;
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical(), surface, &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    VK_CHECK(
        vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical(), surface, &count, formats.data()));
    // UNORM, not SRGB: the renderer's bytes are already the picture's (no conversion on store).
    for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM})
        for (const auto& f : formats)
            if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
    std::string offered;
    for (const auto& f : formats)
        offered += (offered.empty() ? "" : ", ") + std::to_string(f.format) + "/" +
                   std::to_string(f.colorSpace);
    throw Error(std::string(device.properties().deviceName) +
                " offers neither B8G8R8A8_UNORM nor R8G8B8A8_UNORM in the sRGB non-linear colour "
                "space for this window (offered format/colour space: " +
                offered + ")");
}

VkPresentModeKHR choosePresentMode(const Device& device, VkSurfaceKHR surface, bool vsync) {
    if (vsync) return VK_PRESENT_MODE_FIFO_KHR;  // always offered
    uint32_t count = 0;
    VK_CHECK(
        vkGetPhysicalDeviceSurfacePresentModesKHR(device.physical(), surface, &count, nullptr));
    std::vector<VkPresentModeKHR> modes(count);
    VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(device.physical(), surface, &count,
                                                       modes.data()));
    for (VkPresentModeKHR wanted : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
        if (std::find(modes.begin(), modes.end(), wanted) != modes.end()) return wanted;
    return VK_PRESENT_MODE_FIFO_KHR;
}

void checkBlit(const Device& device, VkFormat source, VkFormat target) {
    VkFormatProperties src, dst;
    vkGetPhysicalDeviceFormatProperties(device.physical(), source, &src);
    vkGetPhysicalDeviceFormatProperties(device.physical(), target, &dst);
    if (!(src.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_SRC_BIT) ||
        !(dst.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT))
        throw Error(std::string(device.properties().deviceName) +
                    " cannot blit the rendered image to the window's format " +
                    std::to_string(target));
}

}  // namespace

const char* formatName(VkFormat format) {
    return format == VK_FORMAT_B8G8R8A8_UNORM   ? "B8G8R8A8_UNORM"
           : format == VK_FORMAT_R8G8B8A8_UNORM ? "R8G8B8A8_UNORM"
                                                : "other";
}

const char* presentModeName(VkPresentModeKHR mode) {
    switch (mode) {
        case VK_PRESENT_MODE_IMMEDIATE_KHR:
            return "IMMEDIATE";
        case VK_PRESENT_MODE_MAILBOX_KHR:
            return "MAILBOX";
        case VK_PRESENT_MODE_FIFO_KHR:
            return "FIFO";
        case VK_PRESENT_MODE_FIFO_RELAXED_KHR:
            return "FIFO_RELAXED";
        default:
            return "other";
    }
}

Swapchain::Swapchain(const Device& device, VkSurfaceKHR surface, bool vsync, VkFormat blitSource)
    : device_(&device),
      surface_(surface),
      format_(chooseFormat(device, surface)),
      presentMode_(choosePresentMode(device, surface, vsync)) {
    checkBlit(device, blitSource, format_.format);
    if (!vsync && presentMode_ == VK_PRESENT_MODE_FIFO_KHR)
        fallback_ = "the window offers neither MAILBOX nor IMMEDIATE; using FIFO";
}

std::string Swapchain::describe() const {
    return std::string(formatName(format_.format)) + ", sRGB non-linear, " +
           presentModeName(presentMode_);
}

bool Swapchain::recreate(VkExtent2D framebuffer) {
    VkSurfaceCapabilitiesKHR caps;
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device_->physical(), surface_, &caps));
    VkExtent2D extent = caps.currentExtent;
    if (extent.width == UINT32_MAX) {  // the surface takes the swapchain's size
        extent.width =
            std::clamp(framebuffer.width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent.height =
            std::clamp(framebuffer.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    if (extent.width == 0 || extent.height == 0 || framebuffer.width == 0 ||
        framebuffer.height == 0)
        return false;
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
        throw Error(std::string(device_->properties().deviceName) +
                    ": the window's swapchain images cannot be transfer (blit) targets "
                    "(no VK_IMAGE_USAGE_TRANSFER_DST_BIT); crystals presents by blitting");
    readable_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;

    // One more than the minimum, and at least three: a surface whose minimum is 1 would
    // otherwise double-buffer, which under vsync locks the rate to a fraction of the display's.
    uint32_t imageCount = std::max(caps.minImageCount + 1, 3u);
    if (caps.maxImageCount > 0) imageCount = std::min(imageCount, caps.maxImageCount);
    VkCompositeAlphaFlagBitsKHR alpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    if (!(caps.supportedCompositeAlpha & alpha))
        for (uint32_t bit = 1; bit <= VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR; bit <<= 1)
            if (caps.supportedCompositeAlpha & bit) {
                alpha = static_cast<VkCompositeAlphaFlagBitsKHR>(bit);
                break;
            }

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface_;
    info.minImageCount = imageCount;
    info.imageFormat = format_.format;
    info.imageColorSpace = format_.colorSpace;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    info.imageUsage =
        VK_IMAGE_USAGE_TRANSFER_DST_BIT | (readable_ ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
    // A present queue of another family shares the images (no ownership transfers).
    const uint32_t families[] = {device_->queueFamily(), device_->presentFamily()};
    info.imageSharingMode =
        families[0] == families[1] ? VK_SHARING_MODE_EXCLUSIVE : VK_SHARING_MODE_CONCURRENT;
    info.queueFamilyIndexCount = families[0] == families[1] ? 0 : 2;
    info.pQueueFamilyIndices = families;
    info.preTransform = (caps.supportedTransforms & VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR)
                            ? VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR
                            : caps.currentTransform;
    info.compositeAlpha = alpha;
    info.presentMode = presentMode_;
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain_;
    VkSwapchainKHR swapchain;
    VK_CHECK(vkCreateSwapchainKHR(*device_, &info, nullptr, &swapchain));
    swapchain_ = UniqueSwapchain(*device_, swapchain);  // destroys the old one

    uint32_t count = 0;
    VK_CHECK(vkGetSwapchainImagesKHR(*device_, swapchain_, &count, nullptr));
    images_.resize(count);
    VK_CHECK(vkGetSwapchainImagesKHR(*device_, swapchain_, &count, images_.data()));
    extent_ = extent;
    return true;
}

}  // namespace crystals::vk
