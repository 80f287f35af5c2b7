#include "render/device_limits.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace crystals {

VkSampleCountFlagBits chooseSampleCount(const vk::Device& device, uint32_t requested) {
    const VkSampleCountFlags supported = device.framebufferSampleCounts();
    // The smallest supported count at or above the request (a user asking for 2 on a device
    // of 1 and 4 wants anti-aliasing), else the largest supported one.
    uint32_t chosen = 1;
    for (uint32_t n = 1; n <= 64; n *= 2) {
        if (!(supported & n)) continue;
        chosen = n;
        if (n >= requested) break;
    }
    return static_cast<VkSampleCountFlagBits>(chosen);
}

std::vector<uint32_t> supportedSampleCountList(const vk::Device& device) {
    const VkSampleCountFlags supported = device.framebufferSampleCounts();
    std::vector<uint32_t> counts;
    for (uint32_t n = 1; n <= 64; n *= 2)
        if (supported & n) counts.push_back(n);
    return counts;
}

std::string supportedSampleCounts(const vk::Device& device) {
    std::string counts;
    for (uint32_t n : supportedSampleCountList(device))
        counts += (counts.empty() ? "" : ", ") + std::to_string(n);
    return counts;
}

void checkExtent(const vk::Device& device, VkExtent2D extent) {
    const auto& limits = device.properties().limits;
    const uint32_t maxW = std::min(limits.maxImageDimension2D, limits.maxFramebufferWidth);
    const uint32_t maxH = std::min(limits.maxImageDimension2D, limits.maxFramebufferHeight);
    if (extent.width == 0 || extent.height == 0 || extent.width > maxW || extent.height > maxH)
        throw Error(std::to_string(extent.width) + "x" + std::to_string(extent.height) + ": " +
                    device.properties().deviceName + " renders from 1x1 up to " +
                    std::to_string(maxW) + "x" + std::to_string(maxH));
}

}  // namespace crystals
