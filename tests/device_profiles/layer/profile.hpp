// A device profile: what VK_LAYER_CRYSTALS_device_profile tells the application about lavapipe,
// read from a text file (tests/device_profiles/README.md gives the format). Values the file
// does not name stay lavapipe's; what lavapipe cannot do is never offered (features, formats,
// extensions, surface formats and present modes are the profile's intersected with the driver's).
#pragma once

#define VK_ENABLE_BETA_EXTENSIONS  // VK_KHR_portability_subset
#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace device_profile {

struct LimitSetting {
    std::string name;
    std::vector<double> values;
};

struct QueueFamily {
    VkQueueFamilyProperties properties{};
    bool present = false;  // vkGetPhysicalDeviceSurfaceSupportKHR says yes
};

struct SurfaceProfile {
    uint32_t minImageCount = 0, maxImageCount = 0;  // 0: lavapipe's (max 0: no limit)
    bool extentFromWindow = false;                  // currentExtent is 0xFFFFFFFF
    std::vector<VkSurfaceFormatKHR> formats;        // empty: lavapipe's
    std::vector<VkPresentModeKHR> presentModes;     // empty: lavapipe's
};

struct Portability {
    bool offered = false;
    VkPhysicalDevicePortabilitySubsetFeaturesKHR features{};
    uint32_t vertexStrideAlignment = 1;
};

struct Profile {
    std::string path;
    std::string name;
    std::optional<uint32_t> vendorID, deviceID, apiVersion, driverVersion;
    std::optional<VkPhysicalDeviceType> type;
    std::optional<std::array<uint8_t, VK_UUID_SIZE>> pipelineCacheUUID;
    std::optional<VkDriverId> driverID;
    std::string driverName, driverInfo;
    std::vector<LimitSetting> limits;
    std::array<VkBool32, sizeof(VkPhysicalDeviceFeatures) / sizeof(VkBool32)> features{};
    std::map<std::string, uint32_t> extensions;  // name, spec version
    std::map<VkFormat, VkFormatProperties> formats;
    VkPhysicalDeviceMemoryProperties memory{};
    uint32_t bufferMemoryTypes = ~0u, imageMemoryTypes = ~0u;
    std::vector<QueueFamily> queueFamilies;
    SurfaceProfile surface;
    Portability portability;
};

// Reads the profile; throws std::runtime_error naming the file, line and what was expected.
Profile readProfile(const std::string& path);

// The named field of VkPhysicalDeviceFeatures, or -1.
int featureIndex(const std::string& name);
const char* featureName(int index);
// Sets a limit by name; false when the name or the count of values is wrong.
bool applyLimit(VkPhysicalDeviceLimits& limits, const LimitSetting& setting);
// A portability-subset feature by name, or nullptr.
VkBool32* portabilityFeature(VkPhysicalDevicePortabilitySubsetFeaturesKHR& f,
                             const std::string& name);

}  // namespace device_profile
