#include "vk/device.hpp"

#include <string>
#include <vector>

#include "core/error.hpp"
#include "vk/check.hpp"

namespace crystals::vk {

Device::Device(const GpuInfo& gpu, VkSurfaceKHR surface, const Log& log,
               std::optional<std::span<const std::byte>> pipelineCache)
    : log_(&log), physical_(gpu.handle), properties_(gpu.properties) {
    vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);

    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, families.data());
    bool found = false;
    for (uint32_t i = 0; i < count && !found; ++i) {
        if (!(families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT)) continue;
        VkBool32 presents = VK_TRUE;
        if (surface)
            VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(physical_, i, surface, &presents));
        if (presents) {
            queueFamily_ = i;
            found = true;
        }
    }
    if (!found)
        throw Error(std::string(properties_.deviceName) +
                    " has no queue family that draws and presents to this window");

    float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = queueFamily_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;

    std::vector<const char*> extensions;
    if (surface) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    // A portability driver requires its subset extension to be enabled when it offers it.
    uint32_t extCount = 0;
    VK_CHECK(vkEnumerateDeviceExtensionProperties(physical_, nullptr, &extCount, nullptr));
    std::vector<VkExtensionProperties> offered(extCount);
    VK_CHECK(vkEnumerateDeviceExtensionProperties(physical_, nullptr, &extCount, offered.data()));
    auto isOffered = [&](const char* name) {
        for (const auto& e : offered)
            if (std::string(e.extensionName) == name) return true;
        return false;
    };
    if (isOffered("VK_KHR_portability_subset")) extensions.push_back("VK_KHR_portability_subset");
    // Newer features only when present (the baseline is Vulkan 1.1): the depth resolve of a
    // multisampled scene, for effects sampling depthTexture under MSAA.
    if (isOffered(VK_KHR_CREATE_RENDERPASS_2_EXTENSION_NAME) &&
        isOffered(VK_KHR_DEPTH_STENCIL_RESOLVE_EXTENSION_NAME)) {
        extensions.push_back(VK_KHR_CREATE_RENDERPASS_2_EXTENSION_NAME);
        extensions.push_back(VK_KHR_DEPTH_STENCIL_RESOLVE_EXTENSION_NAME);
        depthResolve_ = true;
    }

    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VkDevice device;
    VK_CHECK(vkCreateDevice(physical_, &info, nullptr, &device));
    volkLoadDevice(device);  // first: vkDestroyDevice is one of the entry points it loads
    device_ = UniqueDevice(device);
    depthResolve_ = depthResolve_ && vkCreateRenderPass2KHR != nullptr;
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
    if (pipelineCache) cache_.emplace(device_.get(), *pipelineCache);
}

std::optional<std::vector<std::byte>> Device::pipelineCacheData() const {
    if (!cache_) return std::nullopt;
    return cache_->data();
}

uint32_t Device::memoryType(uint32_t typeBits, VkMemoryPropertyFlags required) const {
    for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & required) == required)
            return i;
    throw Error("no Vulkan memory type with flags " + std::to_string(required) + " among bits " +
                std::to_string(typeBits) + " on " + properties_.deviceName);
}

VkSampleCountFlags Device::framebufferSampleCounts() const {
    return properties_.limits.framebufferColorSampleCounts &
           properties_.limits.framebufferDepthSampleCounts;
}

}  // namespace crystals::vk
