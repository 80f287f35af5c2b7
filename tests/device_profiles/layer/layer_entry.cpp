// VK_LAYER_CRYSTALS_device_profile: a test-only Vulkan layer that presents lavapipe as the
// device a profile file describes (CRYSTALS_DEVICE_PROFILE=FILE), and rejects the calls that
// device would reject (tests/device_profiles/README.md). This file: the loader's entry, the
// instance's and device's chains, and which calls the layer answers itself.
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "layer_calls.hpp"
#include "layer_state.hpp"
#include "support/layer_chain.hpp"

namespace device_profile {
namespace {

bool loadProfile() {
    State& s = state();
    std::lock_guard lock(s.mutex);
    if (s.profile) return true;
    const char* path = std::getenv("CRYSTALS_DEVICE_PROFILE");
    if (!path || !*path) {
        reject("vkCreateInstance", "CRYSTALS_DEVICE_PROFILE names no profile file");
        return false;
    }
    try {
        s.profile = std::make_unique<Profile>(readProfile(path));
    } catch (const std::exception& e) {
        reject("vkCreateInstance", e.what());
        return false;
    }
    return true;
}

VKAPI_ATTR VkResult VKAPI_CALL CreateInstance(const VkInstanceCreateInfo* info,
                                              const VkAllocationCallbacks* allocator,
                                              VkInstance* instance) {
    const PFN_vkGetInstanceProcAddr next = layer_chain::takeNext(info);
    if (!next) return VK_ERROR_INITIALIZATION_FAILED;
    if (!loadProfile()) return VK_ERROR_INITIALIZATION_FAILED;
    const VkResult r = layer_chain::createInstance(next, info, allocator, instance);
    if (r != VK_SUCCESS) return r;
    InstanceNext n;
    n.GetInstanceProcAddr = next;
    n.instance = *instance;
#define DP_LOAD(name) n.name = reinterpret_cast<PFN_vk##name>(next(*instance, "vk" #name));
    DP_INSTANCE_CALLS(DP_LOAD)
    DP_SURFACE_CALLS(DP_LOAD)
#undef DP_LOAD
    std::lock_guard lock(state().mutex);
    state().instances[key(*instance)] = n;
    return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroyInstance(VkInstance instance,
                                           const VkAllocationCallbacks* allocator) {
    const InstanceNext n = instanceNext(key(instance));
    {
        std::lock_guard lock(state().mutex);
        state().instances.erase(key(instance));
        state().isLavapipe.clear();
    }
    n.DestroyInstance(instance, allocator);
}

struct Entry {
    const char* name;
    PFN_vkVoidFunction fn;
};

#define DP_ENTRY(name) {"vk" #name, reinterpret_cast<PFN_vkVoidFunction>(name)},
const Entry kDeviceEntries[] = {
    DP_DEVICE_CALLS(DP_ENTRY) DP_SWAPCHAIN_CALLS(DP_ENTRY) DP_ENTRY(CreateRenderPass2){
        "vkCreateRenderPass2KHR", reinterpret_cast<PFN_vkVoidFunction>(CreateRenderPass2)},
    {"vkGetBufferMemoryRequirements2KHR",
     reinterpret_cast<PFN_vkVoidFunction>(GetBufferMemoryRequirements2)},
    {"vkGetImageMemoryRequirements2KHR",
     reinterpret_cast<PFN_vkVoidFunction>(GetImageMemoryRequirements2)},
};
const Entry kInstanceEntries[] = {
    DP_ENTRY(CreateInstance) DP_ENTRY(DestroyInstance) DP_INSTANCE_CALLS(DP_ENTRY) DP_SURFACE_CALLS(
        DP_ENTRY){"vkGetPhysicalDeviceProperties2KHR",
                  reinterpret_cast<PFN_vkVoidFunction>(GetPhysicalDeviceProperties2)},
    {"vkGetPhysicalDeviceFeatures2KHR",
     reinterpret_cast<PFN_vkVoidFunction>(GetPhysicalDeviceFeatures2)},
    {"vkGetPhysicalDeviceFormatProperties2KHR",
     reinterpret_cast<PFN_vkVoidFunction>(GetPhysicalDeviceFormatProperties2)},
    {"vkGetPhysicalDeviceImageFormatProperties2KHR",
     reinterpret_cast<PFN_vkVoidFunction>(GetPhysicalDeviceImageFormatProperties2)},
    {"vkGetPhysicalDeviceMemoryProperties2KHR",
     reinterpret_cast<PFN_vkVoidFunction>(GetPhysicalDeviceMemoryProperties2)},
    {"vkGetPhysicalDeviceQueueFamilyProperties2KHR",
     reinterpret_cast<PFN_vkVoidFunction>(GetPhysicalDeviceQueueFamilyProperties2)},
};
#undef DP_ENTRY

template <size_t N>
PFN_vkVoidFunction find(const Entry (&entries)[N], const char* name) {
    for (const Entry& e : entries)
        if (std::strcmp(e.name, name) == 0) return e.fn;
    return nullptr;
}

}  // namespace

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetDeviceProcAddr(VkDevice device, const char* name) {
    if (PFN_vkVoidFunction fn = find(kDeviceEntries, name)) return fn;
    return deviceState(key(device)).next.GetDeviceProcAddr(device, name);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetInstanceProcAddr(VkInstance instance,
                                                             const char* name) {
    if (std::strcmp(name, "vkGetInstanceProcAddr") == 0)
        return reinterpret_cast<PFN_vkVoidFunction>(GetInstanceProcAddr);
    if (PFN_vkVoidFunction fn = find(kInstanceEntries, name)) return fn;
    if (PFN_vkVoidFunction fn = find(kDeviceEntries, name)) return fn;
    if (instance == VK_NULL_HANDLE) return nullptr;
    return instanceNext(key(instance)).GetInstanceProcAddr(instance, name);
}

}  // namespace device_profile

// The loader's entry into the layer (interface version 2: the manifest names no functions).
extern "C" VKAPI_ATTR VkResult VKAPI_CALL
vkNegotiateLoaderLayerInterfaceVersion(VkNegotiateLayerInterface* interface) {
    if (interface->loaderLayerInterfaceVersion < 2) return VK_ERROR_INITIALIZATION_FAILED;
    interface->loaderLayerInterfaceVersion = 2;
    interface->pfnGetInstanceProcAddr = device_profile::GetInstanceProcAddr;
    interface->pfnGetDeviceProcAddr = device_profile::GetDeviceProcAddr;
    interface->pfnGetPhysicalDeviceProcAddr = nullptr;
    return VK_SUCCESS;
}
