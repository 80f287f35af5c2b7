// Physical device choice: discrete, then integrated, then virtual, then CPU, unless the user
// names one by index or by a substring of its name (--gpu); --list-gpus prints them all.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "vk/loader.hpp"

namespace crystals::vk {

struct GpuInfo {
    uint32_t index;
    VkPhysicalDevice handle;
    VkPhysicalDeviceProperties properties;
    bool usable;  // Vulkan 1.1 and a graphics queue
};

// A request (an index or a name) that names no device, or an unusable one. what() says the
// fact; `reason` lets the caller word it as the option it came from.
class GpuRequestError : public Error {
  public:
    enum class Reason { NoSuchIndex, NoSuchName, Unusable };
    GpuRequestError(Reason reason, const std::string& fact) : Error(fact), reason(reason) {}
    Reason reason;
};

std::vector<GpuInfo> listGpus(VkInstance instance);
// One line per device: index, name, type, API and driver versions.
std::string describeGpus(const std::vector<GpuInfo>& gpus);
// Throws GpuRequestError when `request` fits no device, crystals::Error when there is none to
// choose (naming the driver package).
const GpuInfo& chooseGpu(const std::vector<GpuInfo>& gpus,
                         const std::optional<std::string>& request);

const char* deviceTypeName(VkPhysicalDeviceType type);

}  // namespace crystals::vk
