#include "vk/driver_identity.hpp"

#include <cstring>
#include <vector>

#include "vk/check.hpp"

namespace crystals::vk {
namespace {

bool offersDriverProperties(VkPhysicalDevice device) {
    uint32_t count = 0;
    VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr));
    std::vector<VkExtensionProperties> extensions(count);
    VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data()));
    for (const VkExtensionProperties& e : extensions)
        if (std::strcmp(e.extensionName, VK_KHR_DRIVER_PROPERTIES_EXTENSION_NAME) == 0) return true;
    return false;
}

}  // namespace

DriverIdentity driverIdentity(const GpuInfo& gpu) {
    if (!offersDriverProperties(gpu.handle)) return {};
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    vkGetPhysicalDeviceProperties2(gpu.handle, &properties);
    return {driver.driverName, driver.driverInfo};
}

}  // namespace crystals::vk
