#include "vk/physical_device.hpp"

#include <algorithm>
#include <charconv>

#include "core/error.hpp"
#include "vk/check.hpp"

namespace crystals::vk {
namespace {

int typeRank(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return 3;
        default:
            return 4;
    }
}

bool hasGraphicsQueue(VkPhysicalDevice device) {
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    return std::any_of(families.begin(), families.end(), [](const VkQueueFamilyProperties& f) {
        return (f.queueFlags & VK_QUEUE_GRAPHICS_BIT) != 0;
    });
}

std::string versionText(uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) +
           "." + std::to_string(VK_API_VERSION_PATCH(v));
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

}  // namespace

const char* deviceTypeName(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return "discrete";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return "integrated";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return "virtual";
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return "cpu";
        default:
            return "other";
    }
}

std::vector<GpuInfo> listGpus(VkInstance instance) {
    uint32_t count = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
    std::vector<GpuInfo> gpus;
    for (uint32_t i = 0; i < count; ++i) {
        GpuInfo info{i, devices[i], {}, false};
        vkGetPhysicalDeviceProperties(devices[i], &info.properties);
        info.usable =
            info.properties.apiVersion >= VK_API_VERSION_1_1 && hasGraphicsQueue(devices[i]);
        gpus.push_back(info);
    }
    return gpus;
}

std::string describeGpus(const std::vector<GpuInfo>& gpus) {
    std::string text;
    for (const auto& gpu : gpus) {
        text += std::to_string(gpu.index) + ": " + gpu.properties.deviceName + " (" +
                deviceTypeName(gpu.properties.deviceType) + ", Vulkan " +
                versionText(gpu.properties.apiVersion) + ", driver " +
                std::to_string(gpu.properties.driverVersion) +
                (gpu.usable ? "" : ", unusable: needs Vulkan 1.1 and a graphics queue") + ")\n";
    }
    return text;
}

const GpuInfo& chooseGpu(const std::vector<GpuInfo>& gpus,
                         const std::optional<std::string>& request) {
    if (gpus.empty())
        throw Error(
            "no Vulkan device found: install a driver, e.g. the mesa-vulkan-drivers package for "
            "lavapipe");
    if (request) {
        uint32_t index = 0;
        const char* end = request->data() + request->size();
        auto [ptr, ec] = std::from_chars(request->data(), end, index);
        const GpuInfo* match = nullptr;
        using Reason = GpuRequestError::Reason;
        if (ec == std::errc() && ptr == end) {
            if (index >= gpus.size())
                throw GpuRequestError(Reason::NoSuchIndex,
                                      "no device has index " + std::to_string(index) +
                                          " (there are " + std::to_string(gpus.size()) + ")");
            match = &gpus[index];
        } else {
            for (const auto& gpu : gpus)
                if (lower(gpu.properties.deviceName).find(lower(*request)) != std::string::npos) {
                    match = &gpu;
                    break;
                }
            if (!match)
                throw GpuRequestError(Reason::NoSuchName, "no device name contains \"" + *request +
                                                              "\"; devices:\n" +
                                                              describeGpus(gpus));
        }
        if (!match->usable)
            throw GpuRequestError(Reason::Unusable, std::string(match->properties.deviceName) +
                                                        " lacks Vulkan 1.1 or a graphics queue");
        return *match;
    }
    const GpuInfo* best = nullptr;
    for (const auto& gpu : gpus)
        if (gpu.usable &&
            (!best || typeRank(gpu.properties.deviceType) < typeRank(best->properties.deviceType)))
            best = &gpu;
    if (!best)
        throw Error("no suitable Vulkan device (1.1 with a graphics queue); devices:\n" +
                    describeGpus(gpus));
    return *best;
}

}  // namespace crystals::vk
