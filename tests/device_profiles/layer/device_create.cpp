// vkCreateDevice on the emulated device: only what it offers may be enabled (extensions,
// features, queues); a portability driver's subset extension must be. The driver gets its own
// terms: every queue is lavapipe's one queue, VK_KHR_portability_subset stays with the layer.
#include <algorithm>
#include <cstring>

#include "layer_calls.hpp"
#include "support/layer_chain.hpp"

namespace device_profile {
namespace {

std::vector<std::string> offeredExtensions(VkPhysicalDevice physical) {
    uint32_t count = 0;
    EnumerateDeviceExtensionProperties(physical, nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> props(count);
    EnumerateDeviceExtensionProperties(physical, nullptr, &count, props.data());
    std::vector<std::string> names;
    for (const auto& p : props) names.push_back(p.extensionName);
    return names;
}

bool checkFeatures(VkPhysicalDevice physical, const VkPhysicalDeviceFeatures& wanted) {
    VkPhysicalDeviceFeatures offered{};
    GetPhysicalDeviceFeatures(physical, &offered);
    const auto* w = reinterpret_cast<const VkBool32*>(&wanted);
    const auto* o = reinterpret_cast<const VkBool32*>(&offered);
    for (size_t i = 0; i < sizeof wanted / sizeof(VkBool32); ++i)
        if (w[i] && !o[i]) {
            reject("vkCreateDevice", std::string("feature ") + featureName(int(i)) +
                                         " is enabled but the device does not offer it");
            return false;
        }
    return true;
}

VkResult checkRequest(VkPhysicalDevice physical, const VkDeviceCreateInfo& info,
                      VkPhysicalDeviceFeatures& enabled) {
    const std::vector<std::string> offered = offeredExtensions(physical);
    bool portability = false;
    for (uint32_t i = 0; i < info.enabledExtensionCount; ++i) {
        const std::string name = info.ppEnabledExtensionNames[i];
        portability = portability || name == "VK_KHR_portability_subset";
        if (std::find(offered.begin(), offered.end(), name) == offered.end()) {
            reject("vkCreateDevice", "extension " + name + " is enabled but not offered");
            return VK_ERROR_EXTENSION_NOT_PRESENT;
        }
    }
    if (profile().portability.offered && !portability) {
        reject("vkCreateDevice",
               "VK_KHR_portability_subset is offered, so it must be enabled "
               "(VUID-VkDeviceCreateInfo-pProperties-04451)");
        return VK_ERROR_INITIALIZATION_FAILED;
    }
    if (info.pEnabledFeatures) enabled = *info.pEnabledFeatures;
    for (auto* s = static_cast<const VkBaseInStructure*>(info.pNext); s; s = s->pNext)
        if (s->sType == VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2)
            enabled = reinterpret_cast<const VkPhysicalDeviceFeatures2*>(s)->features;
    if (!checkFeatures(physical, enabled)) return VK_ERROR_FEATURE_NOT_PRESENT;
    const auto& families = profile().queueFamilies;
    for (uint32_t i = 0; i < info.queueCreateInfoCount; ++i) {
        const VkDeviceQueueCreateInfo& q = info.pQueueCreateInfos[i];
        if (q.queueFamilyIndex >= families.size() ||
            q.queueCount > families[q.queueFamilyIndex].properties.queueCount) {
            reject("vkCreateDevice", "queue family " + std::to_string(q.queueFamilyIndex) +
                                         " has no " + std::to_string(q.queueCount) + " queues");
            return VK_ERROR_INITIALIZATION_FAILED;
        }
    }
    return VK_SUCCESS;
}

// The portability-subset feature struct, unknown to lavapipe, unlinked while the driver runs.
struct Unlinked {
    VkBaseOutStructure* before = nullptr;
    VkBaseOutStructure* removed = nullptr;
    ~Unlinked() {
        if (before) before->pNext = removed;
    }
};

void unlinkPortability(VkDeviceCreateInfo& info, Unlinked& u) {
    auto* prev = reinterpret_cast<VkBaseOutStructure*>(&info);
    for (auto* s = prev->pNext; s; prev = s, s = s->pNext)
        if (s->sType == VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PORTABILITY_SUBSET_FEATURES_KHR) {
            u.before = prev;
            u.removed = s;
            prev->pNext = s->pNext;
            return;
        }
}

VkResult createOnDriver(VkPhysicalDevice physical, const VkDeviceCreateInfo& info,
                        const VkAllocationCallbacks* allocator, VkDevice* device) {
    std::vector<const char*> extensions;
    for (uint32_t i = 0; i < info.enabledExtensionCount; ++i)
        if (std::strcmp(info.ppEnabledExtensionNames[i], "VK_KHR_portability_subset") != 0)
            extensions.push_back(info.ppEnabledExtensionNames[i]);
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue.queueFamilyIndex = 0;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;
    VkDeviceCreateInfo real = info;
    real.queueCreateInfoCount = 1;
    real.pQueueCreateInfos = &queue;
    real.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    real.ppEnabledExtensionNames = extensions.data();
    Unlinked unlinked;
    unlinkPortability(real, unlinked);
    return instanceNext(key(physical)).CreateDevice(physical, &real, allocator, device);
}

}  // namespace

VkResult CreateDevice(VkPhysicalDevice physical, const VkDeviceCreateInfo* info,
                      const VkAllocationCallbacks* allocator, VkDevice* device) {
    const PFN_vkGetDeviceProcAddr next = layer_chain::takeNext(info);
    if (!next) return VK_ERROR_INITIALIZATION_FAILED;
    const bool emulated = emulates(physical);
    VkPhysicalDeviceFeatures enabled{};
    if (emulated) {
        const VkResult r = checkRequest(physical, *info, enabled);
        if (r != VK_SUCCESS) return r;
    }
    const VkResult r =
        emulated ? createOnDriver(physical, *info, allocator, device)
                 : instanceNext(key(physical)).CreateDevice(physical, info, allocator, device);
    if (r != VK_SUCCESS) return r;
    std::lock_guard lock(state().mutex);
    DeviceState& d = state().devices[key(*device)];  // in place: it holds a mutex
    d.physical = physical;
    d.emulated = emulated;
    d.enabledFeatures = enabled;
    for (uint32_t i = 0; i < info->enabledExtensionCount; ++i)
        d.enabledExtensions.push_back(info->ppEnabledExtensionNames[i]);
    d.heapUse.assign(VK_MAX_MEMORY_HEAPS, 0);
#define DP_LOAD(name) d.next.name = reinterpret_cast<PFN_vk##name>(next(*device, "vk" #name));
    DP_DEVICE_CALLS(DP_LOAD)
    DP_SWAPCHAIN_CALLS(DP_LOAD)
    DP_LOAD(CreateRenderPass2)
#undef DP_LOAD
    if (!d.next.CreateRenderPass2)
        d.next.CreateRenderPass2 =
            reinterpret_cast<PFN_vkCreateRenderPass2>(next(*device, "vkCreateRenderPass2KHR"));
    d.next.GetDeviceProcAddr = next;
    return VK_SUCCESS;
}

void DestroyDevice(VkDevice device, const VkAllocationCallbacks* allocator) {
    const PFN_vkDestroyDevice destroy = deviceState(key(device)).next.DestroyDevice;
    {
        std::lock_guard lock(state().mutex);
        state().devices.erase(key(device));
    }
    destroy(device, allocator);
}

}  // namespace device_profile
