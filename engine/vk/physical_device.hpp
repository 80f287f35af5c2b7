// Physical device choice: discrete, then integrated, then virtual, then CPU, unless the user
// names one by index or by a substring of its name (--gpu); --list-gpus prints them all.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vk/loader.hpp"

namespace crystals::vk {

struct GpuInfo {
    uint32_t index;
    VkPhysicalDevice handle;
    VkPhysicalDeviceProperties properties;
    bool usable;  // Vulkan 1.1 and a graphics queue
};

std::vector<GpuInfo> listGpus(VkInstance instance);
// One line per device: index, name, type, API and driver versions.
std::string describeGpus(const std::vector<GpuInfo>& gpus);
// Throws crystals::Error when none fits (naming what `request` matched, or the driver package).
const GpuInfo& chooseGpu(const std::vector<GpuInfo>& gpus,
                         const std::optional<std::string>& request);

const char* deviceTypeName(VkPhysicalDeviceType type);

}  // namespace crystals::vk
