// VK_LAYER_CRYSTALS_device_profile's state: the next layer's entry points per instance and per
// device, the profile, and what the layer tracks (memory, images) to enforce it.
#pragma once

#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "profile.hpp"

namespace device_profile {

#define DP_INSTANCE_CALLS(X)                                                                     \
    X(DestroyInstance)                                                                           \
    X(CreateDevice)                                                                              \
    X(EnumerateDeviceExtensionProperties)                                                        \
    X(GetPhysicalDeviceProperties)                                                               \
    X(GetPhysicalDeviceProperties2)                                                              \
    X(GetPhysicalDeviceFeatures) X(GetPhysicalDeviceFeatures2)                                   \
        X(GetPhysicalDeviceFormatProperties) X(GetPhysicalDeviceFormatProperties2)               \
            X(GetPhysicalDeviceImageFormatProperties) X(GetPhysicalDeviceImageFormatProperties2) \
                X(GetPhysicalDeviceMemoryProperties) X(GetPhysicalDeviceMemoryProperties2)       \
                    X(GetPhysicalDeviceQueueFamilyProperties)                                    \
                        X(GetPhysicalDeviceQueueFamilyProperties2)

#define DP_SURFACE_CALLS(X)                    \
    X(GetPhysicalDeviceSurfaceSupportKHR)      \
    X(GetPhysicalDeviceSurfaceCapabilitiesKHR) \
    X(GetPhysicalDeviceSurfaceFormatsKHR) X(GetPhysicalDeviceSurfacePresentModesKHR)

#define DP_DEVICE_CALLS(X)                                                                    \
    X(GetDeviceProcAddr)                                                                      \
    X(DestroyDevice)                                                                          \
    X(GetDeviceQueue)                                                                         \
    X(AllocateMemory)                                                                         \
    X(FreeMemory)                                                                             \
    X(MapMemory) X(UnmapMemory) X(FlushMappedMemoryRanges) X(InvalidateMappedMemoryRanges)    \
        X(QueueSubmit) X(GetBufferMemoryRequirements) X(GetImageMemoryRequirements)           \
            X(GetBufferMemoryRequirements2) X(GetImageMemoryRequirements2) X(CreateImage)     \
                X(DestroyImage) X(CreateImageView) X(CreateSampler) X(CreateRenderPass)       \
                    X(CreateGraphicsPipelines) X(CmdBlitImage) X(CreateCommandPool)           \
                        X(CmdPipelineBarrier) X(CreateBuffer) X(CreateEvent) X(QueueWaitIdle) \
                            X(GetPipelineCacheData) X(CreatePipelineCache)

#define DP_SWAPCHAIN_CALLS(X) X(CreateSwapchainKHR) X(QueuePresentKHR)

#define DP_DECLARE(name) PFN_vk##name name = nullptr;

struct InstanceNext {
    PFN_vkGetInstanceProcAddr GetInstanceProcAddr = nullptr;
    VkInstance instance = VK_NULL_HANDLE;
    DP_INSTANCE_CALLS(DP_DECLARE)
    DP_SURFACE_CALLS(DP_DECLARE)
};

struct DeviceNext {
    DP_DEVICE_CALLS(DP_DECLARE)
    DP_SWAPCHAIN_CALLS(DP_DECLARE)
    PFN_vkCreateRenderPass2 CreateRenderPass2 = nullptr;
};

// A mapped allocation of a memory type that is not HOST_COHERENT on the emulated device: the
// application writes to `shadow`; only flushes reach the driver's memory, and `synced` is what
// both last agreed on (a byte of `shadow` that differs from it was written and not flushed).
struct Mapping {
    VkDeviceSize offset = 0, size = 0;
    void* real = nullptr;
    std::vector<unsigned char> shadow, synced;
};

struct Allocation {
    uint32_t type = 0;  // the emulated index
    VkDeviceSize size = 0;
    std::unique_ptr<Mapping> mapping;  // only for non-coherent types
    bool mapped = false;
};

struct ImageInfo {
    VkFormat format;
    VkImageTiling tiling;
};

// A dispatchable handle of the layer's own: its first word is the loader's dispatch pointer,
// as every dispatchable handle's, so the layers above take it for a queue of the device.
struct QueueAlias {
    void* dispatch;
    VkQueue real;
};

struct DeviceState {
    DeviceNext next;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    bool emulated = false;
    std::vector<VkDeviceSize> heapUse;
    std::unordered_map<VkDeviceMemory, Allocation> memory;
    std::unordered_map<VkImage, ImageInfo> images;
    std::vector<std::string> enabledExtensions;
    // The application's queues other than (0, 0), each its own handle for lavapipe's one queue.
    std::unordered_map<uint64_t, std::unique_ptr<struct QueueAlias>> aliases;
    std::mutex queueMutex;  // the one real queue, behind every emulated one
    VkPhysicalDeviceFeatures enabledFeatures{};
};

struct State {
    std::recursive_mutex mutex;
    std::unique_ptr<Profile> profile;
    std::unordered_map<void*, InstanceNext> instances;
    std::unordered_map<void*, DeviceState> devices;
    std::unordered_map<VkPhysicalDevice, bool> isLavapipe;
};

State& state();

template <typename Handle>
void* key(Handle h) {
    return *reinterpret_cast<void**>(h);
}

InstanceNext& instanceNext(void* k);
DeviceState& deviceState(void* k);
// The profile applies to this physical device (it is lavapipe and a profile is loaded).
bool emulates(VkPhysicalDevice physical);
const Profile& profile();

// A call the emulated device would reject: one line on stderr, `device profile: CALL: RULE`.
void reject(const char* call, const std::string& rule);

}  // namespace device_profile
