// The window surface as the emulated device sees it: which queue families present, image
// counts, the extent (0xFFFFFFFF: the window decides), formats and present modes, each the
// profile's within what lavapipe's swapchain can do.
#include <algorithm>

#include "layer_calls.hpp"

namespace device_profile {
namespace {

template <typename T>
VkResult copyOut(const std::vector<T>& items, uint32_t* count, T* out) {
    if (!out) {
        *count = static_cast<uint32_t>(items.size());
        return VK_SUCCESS;
    }
    const uint32_t n = std::min<uint32_t>(*count, items.size());
    std::copy_n(items.begin(), n, out);
    *count = n;
    return n < items.size() ? VK_INCOMPLETE : VK_SUCCESS;
}

// What the driver lists through `call` (a Vulkan enumeration: the count, then the items).
template <typename T, typename Call>
VkResult driverList(std::vector<T>& items, Call&& call) {
    uint32_t count = 0;
    const VkResult r = call(&count, nullptr);
    if (r != VK_SUCCESS) return r;
    items.resize(count);
    return call(&count, items.data());
}

}  // namespace

VkResult GetPhysicalDeviceSurfaceSupportKHR(VkPhysicalDevice physical, uint32_t family,
                                            VkSurfaceKHR surface, VkBool32* supported) {
    const InstanceNext& n = instanceNext(key(physical));
    if (!emulates(physical))
        return n.GetPhysicalDeviceSurfaceSupportKHR(physical, family, surface, supported);
    if (family >= profile().queueFamilies.size()) {
        reject("vkGetPhysicalDeviceSurfaceSupportKHR",
               "queueFamilyIndex " + std::to_string(family) + " is not below the " +
                   std::to_string(profile().queueFamilies.size()) + " families");
        return VK_ERROR_VALIDATION_FAILED_EXT;
    }
    const VkResult r = n.GetPhysicalDeviceSurfaceSupportKHR(physical, 0, surface, supported);
    *supported = *supported && profile().queueFamilies[family].present;
    return r;
}

VkResult GetPhysicalDeviceSurfaceCapabilitiesKHR(VkPhysicalDevice physical, VkSurfaceKHR surface,
                                                 VkSurfaceCapabilitiesKHR* caps) {
    const VkResult r = instanceNext(key(physical))
                           .GetPhysicalDeviceSurfaceCapabilitiesKHR(physical, surface, caps);
    if (r != VK_SUCCESS || !emulates(physical)) return r;
    const SurfaceProfile& s = profile().surface;
    if (s.minImageCount) caps->minImageCount = s.minImageCount;
    if (s.minImageCount) caps->maxImageCount = s.maxImageCount;
    if (s.extentFromWindow) {
        caps->currentExtent = {0xFFFFFFFFu, 0xFFFFFFFFu};
        caps->minImageExtent = {1, 1};
    }
    const uint32_t maxSide = emulatedLimits(physical).maxImageDimension2D;
    caps->maxImageExtent.width = std::min(caps->maxImageExtent.width, maxSide);
    caps->maxImageExtent.height = std::min(caps->maxImageExtent.height, maxSide);
    return r;
}

VkResult GetPhysicalDeviceSurfaceFormatsKHR(VkPhysicalDevice physical, VkSurfaceKHR surface,
                                            uint32_t* count, VkSurfaceFormatKHR* out) {
    const InstanceNext& n = instanceNext(key(physical));
    if (!emulates(physical) || profile().surface.formats.empty())
        return n.GetPhysicalDeviceSurfaceFormatsKHR(physical, surface, count, out);
    std::vector<VkSurfaceFormatKHR> real;
    const VkResult r = driverList(real, [&](uint32_t* c, VkSurfaceFormatKHR* items) {
        return n.GetPhysicalDeviceSurfaceFormatsKHR(physical, surface, c, items);
    });
    if (r != VK_SUCCESS) return r;
    std::vector<VkSurfaceFormatKHR> offered;
    for (const VkSurfaceFormatKHR& f : profile().surface.formats)
        if (std::any_of(real.begin(), real.end(), [&](const VkSurfaceFormatKHR& g) {
                return g.format == f.format && g.colorSpace == f.colorSpace;
            }))
            offered.push_back(f);
    return copyOut(offered, count, out);
}

VkResult GetPhysicalDeviceSurfacePresentModesKHR(VkPhysicalDevice physical, VkSurfaceKHR surface,
                                                 uint32_t* count, VkPresentModeKHR* out) {
    const InstanceNext& n = instanceNext(key(physical));
    if (!emulates(physical) || profile().surface.presentModes.empty())
        return n.GetPhysicalDeviceSurfacePresentModesKHR(physical, surface, count, out);
    std::vector<VkPresentModeKHR> real;
    const VkResult r = driverList(real, [&](uint32_t* c, VkPresentModeKHR* items) {
        return n.GetPhysicalDeviceSurfacePresentModesKHR(physical, surface, c, items);
    });
    if (r != VK_SUCCESS) return r;
    std::vector<VkPresentModeKHR> offered;
    for (VkPresentModeKHR m : profile().surface.presentModes)
        if (std::find(real.begin(), real.end(), m) != real.end()) offered.push_back(m);
    return copyOut(offered, count, out);
}

}  // namespace device_profile
