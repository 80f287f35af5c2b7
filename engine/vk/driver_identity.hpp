// Who drives a device, in its own words (VkPhysicalDeviceDriverProperties): what a picture's
// provenance names (app/shared/provenance) beside the device's name and driver version.
#pragma once

#include <string>

#include "vk/physical_device.hpp"

namespace crystals::vk {

struct DriverIdentity {
    std::string name;  // "llvmpipe"
    std::string info;  // "Mesa 22.3.6 (LLVM 15.0.6)"
};

// Empty fields when the device does not offer VK_KHR_driver_properties (core in Vulkan 1.2, but
// our instance asks for 1.1, so the extension is what allows the query).
DriverIdentity driverIdentity(const GpuInfo& gpu);

}  // namespace crystals::vk
