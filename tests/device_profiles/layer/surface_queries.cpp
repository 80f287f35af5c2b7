// The window surface as the emulated device sees it: which queue families present, image
// counts, the extent (0xFFFFFFFF: the window decides), formats and present modes, each the
// profile's within what lavapipe's swapchain can do.
#include <algorithm>
#include <functional>

#include "enumeration.hpp"
#include "layer_calls.hpp"

namespace device_profile {
namespace {

// A list of the surface's (formats, present modes) as the emulated device has it: the
// profile's `wanted` that the driver lists too through `query` (`same` compares two); the
// driver's own when the device is not emulated or the profile names none.
template <typename T, typename Query, typename Same>
VkResult surfaceList(VkPhysicalDevice physical, VkSurfaceKHR surface, uint32_t* count, T* out,
                     Query InstanceNext::*query, std::vector<T> SurfaceProfile::*wanted,
                     Same&& same) {
    const InstanceNext& n = instanceNext(key(physical));
    const auto driver = [&](uint32_t* c, T* items) {
        return (n.*query)(physical, surface, c, items);
    };
    if (!emulates(physical) || (profile().surface.*wanted).empty()) return driver(count, out);
    return offeredByBoth(profile().surface.*wanted, driver, same, count, out);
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
    return surfaceList(physical, surface, count, out,
                       &InstanceNext::GetPhysicalDeviceSurfaceFormatsKHR, &SurfaceProfile::formats,
                       [](const VkSurfaceFormatKHR& g, const VkSurfaceFormatKHR& f) {
                           return g.format == f.format && g.colorSpace == f.colorSpace;
                       });
}

VkResult GetPhysicalDeviceSurfacePresentModesKHR(VkPhysicalDevice physical, VkSurfaceKHR surface,
                                                 uint32_t* count, VkPresentModeKHR* out) {
    return surfaceList(physical, surface, count, out,
                       &InstanceNext::GetPhysicalDeviceSurfacePresentModesKHR,
                       &SurfaceProfile::presentModes, std::equal_to<VkPresentModeKHR>());
}

}  // namespace device_profile
