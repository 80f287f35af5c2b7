#include "vk/device.hpp"

#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "vk/check.hpp"
#include "vk/huge_pages.hpp"

namespace crystals::vk {

Device::Device(const GpuInfo& gpu, VkSurfaceKHR surface, const Log& log,
               std::optional<std::span<const std::byte>> pipelineCache)
    : log_(&log), physical_(gpu.handle), properties_(gpu.properties) {
    vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);

    chooseQueueFamilies(surface);
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfos[2] = {{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO},
                                             {VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO}};
    queueInfos[0].queueFamilyIndex = queueFamily_;
    queueInfos[1].queueFamilyIndex = presentFamily_;
    for (auto& q : queueInfos) {
        q.queueCount = 1;
        q.pQueuePriorities = &priority;
    }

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
    info.queueCreateInfoCount = presentFamily_ == queueFamily_ ? 1 : 2;
    info.pQueueCreateInfos = queueInfos;
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VkDevice device;
    VK_CHECK(vkCreateDevice(physical_, &info, nullptr, &device));
    volkLoadDevice(device);  // first: vkDestroyDevice is one of the entry points it loads
    device_ = UniqueDevice(device);
    depthResolve_ = depthResolve_ && vkCreateRenderPass2KHR != nullptr;
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
    vkGetDeviceQueue(device_, presentFamily_, 0, &presentQueue_);
    if (pipelineCache) cache_.emplace(device_.get(), *pipelineCache);
    allocator_ = std::make_unique<Allocator>(device_.get(), memory_, properties_.limits,
                                             memoryIsProcessMemory(*this));
}

std::optional<std::vector<std::byte>> Device::pipelineCacheData() const {
    if (!cache_) return std::nullopt;
    return cache_->data();
}

// The graphics family that presents to the surface, else the first graphics family and the
// first family that presents (a device whose graphics queues cannot present, as the Vulkan 1.1
// minimum allows): the swapchain's images are then shared by both (Swapchain::recreate).
void Device::chooseQueueFamilies(VkSurfaceKHR surface) {
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, families.data());
    std::vector<bool> presents(count, true);
    if (surface)
        for (uint32_t i = 0; i < count; ++i) {
            VkBool32 yes = VK_FALSE;
            VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(physical_, i, surface, &yes));
            presents[i] = yes == VK_TRUE;
        }
    std::optional<uint32_t> graphics, present;
    for (uint32_t i = 0; i < count; ++i) {
        const bool draws = (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) != 0;
        if (draws && presents[i]) {
            graphics = present = i;
            break;
        }
        if (draws && !graphics) graphics = i;
        if (presents[i] && !present) present = i;
    }
    if (!graphics || !present)
        throw Error(std::string(properties_.deviceName) +
                    " has no queue family that draws and presents to this window");
    queueFamily_ = *graphics;
    presentFamily_ = *present;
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
