// VK_LAYER_CRYSTALS_fault: a test-only Vulkan layer that makes one chosen call fail, as a lost
// device or exhausted memory would, so that the tests see how crystals ends. An implicit layer
// that CRYSTALS_FAULT_LAYER=1 enables (tests/fault_layer/CMakeLists.txt), configured by the
// environment of the process (tests/fault_layer/fault_test.cpp sets it):
//   CRYSTALS_FAULT_CALL    vkQueueSubmit, vkAllocateMemory, vkAcquireNextImageKHR,
//                          vkWaitForFences or vkQueuePresentKHR
//   CRYSTALS_FAULT_RESULT  VK_ERROR_DEVICE_LOST (default) or VK_ERROR_OUT_OF_DEVICE_MEMORY
//   CRYSTALS_FAULT_AFTER   how many calls succeed first (default 0)
// From then on every call of that function fails the same way (a lost device stays lost),
// without reaching the layers below or the driver; each failure is announced on stderr.
// Everything else passes through. The layer sits above the validation layer (implicit layers
// are nearer the application), so validation never sees the calls that failed.
#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <unordered_map>

#include "support/layer_chain.hpp"

namespace {

struct Fault {
    std::string call;
    VkResult result = VK_ERROR_DEVICE_LOST;
    unsigned long after = 0;
    unsigned long calls = 0;  // of `call` so far
};

const char* resultName(VkResult r) {
    return r == VK_ERROR_OUT_OF_DEVICE_MEMORY ? "VK_ERROR_OUT_OF_DEVICE_MEMORY"
                                              : "VK_ERROR_DEVICE_LOST";
}

Fault readFault() {
    Fault f;
    if (const char* call = std::getenv("CRYSTALS_FAULT_CALL")) f.call = call;
    if (const char* result = std::getenv("CRYSTALS_FAULT_RESULT");
        result && std::strcmp(result, "VK_ERROR_OUT_OF_DEVICE_MEMORY") == 0)
        f.result = VK_ERROR_OUT_OF_DEVICE_MEMORY;
    if (const char* after = std::getenv("CRYSTALS_FAULT_AFTER"))
        f.after = std::strtoul(after, nullptr, 10);
    return f;
}

// The next layer's entry points, per instance or device, keyed by the loader's dispatch
// pointer (the first word of every dispatchable handle; queues share their device's).
struct InstanceNext {
    PFN_vkGetInstanceProcAddr getInstanceProcAddr;
    PFN_vkDestroyInstance destroyInstance;
    PFN_vkCreateDevice createDevice;
};
struct DeviceNext {
    PFN_vkGetDeviceProcAddr getDeviceProcAddr;
    PFN_vkDestroyDevice destroyDevice;
    PFN_vkQueueSubmit queueSubmit;
    PFN_vkAllocateMemory allocateMemory;
    PFN_vkAcquireNextImageKHR acquireNextImage;
    PFN_vkWaitForFences waitForFences;
    PFN_vkQueuePresentKHR queuePresent;
};

struct State {
    std::mutex mutex;
    Fault fault = readFault();
    std::unordered_map<void*, InstanceNext> instances;
    std::unordered_map<void*, DeviceNext> devices;
};

State& state() {
    static State s;  // the loader may call in before any static initialiser order holds
    return s;
}

template <typename Handle>
void* key(Handle h) {
    return *reinterpret_cast<void**>(h);
}

DeviceNext deviceNext(void* k) {
    std::lock_guard lock(state().mutex);
    return state().devices.at(k);
}

// True when this call of `name` is to fail.
bool failNow(const char* name) {
    State& s = state();
    std::lock_guard lock(s.mutex);
    if (s.fault.call != name) return false;
    if (s.fault.calls++ < s.fault.after) return false;
    std::fprintf(stderr, "fault layer: %s call %lu returns %s\n", name, s.fault.calls,
                 resultName(s.fault.result));
    return true;
}

VkResult result() {
    return state().fault.result;
}

VKAPI_ATTR VkResult VKAPI_CALL CreateInstance(const VkInstanceCreateInfo* info,
                                              const VkAllocationCallbacks* allocator,
                                              VkInstance* instance) {
    const PFN_vkGetInstanceProcAddr next = layer_chain::takeNext(info);
    if (!next) return VK_ERROR_INITIALIZATION_FAILED;
    const VkResult r = layer_chain::createInstance(next, info, allocator, instance);
    if (r != VK_SUCCESS) return r;
    InstanceNext n{next,
                   reinterpret_cast<PFN_vkDestroyInstance>(next(*instance, "vkDestroyInstance")),
                   reinterpret_cast<PFN_vkCreateDevice>(next(*instance, "vkCreateDevice"))};
    std::lock_guard lock(state().mutex);
    state().instances[key(*instance)] = n;
    return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroyInstance(VkInstance instance,
                                           const VkAllocationCallbacks* allocator) {
    InstanceNext n;
    {
        std::lock_guard lock(state().mutex);
        n = state().instances.at(key(instance));
        state().instances.erase(key(instance));
    }
    n.destroyInstance(instance, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateDevice(VkPhysicalDevice physical,
                                            const VkDeviceCreateInfo* info,
                                            const VkAllocationCallbacks* allocator,
                                            VkDevice* device) {
    const PFN_vkGetDeviceProcAddr next = layer_chain::takeNext(info);
    if (!next) return VK_ERROR_INITIALIZATION_FAILED;
    InstanceNext in;
    {
        std::lock_guard lock(state().mutex);
        in = state().instances.at(key(physical));
    }
    const VkResult r = in.createDevice(physical, info, allocator, device);
    if (r != VK_SUCCESS) return r;
    auto get = [&](const char* name) { return next(*device, name); };
    DeviceNext n{next,
                 reinterpret_cast<PFN_vkDestroyDevice>(get("vkDestroyDevice")),
                 reinterpret_cast<PFN_vkQueueSubmit>(get("vkQueueSubmit")),
                 reinterpret_cast<PFN_vkAllocateMemory>(get("vkAllocateMemory")),
                 reinterpret_cast<PFN_vkAcquireNextImageKHR>(get("vkAcquireNextImageKHR")),
                 reinterpret_cast<PFN_vkWaitForFences>(get("vkWaitForFences")),
                 reinterpret_cast<PFN_vkQueuePresentKHR>(get("vkQueuePresentKHR"))};
    std::lock_guard lock(state().mutex);
    state().devices[key(*device)] = n;
    return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroyDevice(VkDevice device, const VkAllocationCallbacks* allocator) {
    const DeviceNext n = deviceNext(key(device));
    {
        std::lock_guard lock(state().mutex);
        state().devices.erase(key(device));
    }
    n.destroyDevice(device, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL QueueSubmit(VkQueue queue, uint32_t count,
                                           const VkSubmitInfo* submits, VkFence fence) {
    if (failNow("vkQueueSubmit")) return result();
    return deviceNext(key(queue)).queueSubmit(queue, count, submits, fence);
}

VKAPI_ATTR VkResult VKAPI_CALL AllocateMemory(VkDevice device, const VkMemoryAllocateInfo* info,
                                              const VkAllocationCallbacks* allocator,
                                              VkDeviceMemory* memory) {
    if (failNow("vkAllocateMemory")) return result();
    return deviceNext(key(device)).allocateMemory(device, info, allocator, memory);
}

VKAPI_ATTR VkResult VKAPI_CALL AcquireNextImage(VkDevice device, VkSwapchainKHR swapchain,
                                                uint64_t timeout, VkSemaphore semaphore,
                                                VkFence fence, uint32_t* index) {
    if (failNow("vkAcquireNextImageKHR")) return result();
    return deviceNext(key(device))
        .acquireNextImage(device, swapchain, timeout, semaphore, fence, index);
}

VKAPI_ATTR VkResult VKAPI_CALL WaitForFences(VkDevice device, uint32_t count, const VkFence* fences,
                                             VkBool32 all, uint64_t timeout) {
    if (failNow("vkWaitForFences")) return result();
    return deviceNext(key(device)).waitForFences(device, count, fences, all, timeout);
}

VKAPI_ATTR VkResult VKAPI_CALL QueuePresent(VkQueue queue, const VkPresentInfoKHR* info) {
    if (failNow("vkQueuePresentKHR")) return result();
    return deviceNext(key(queue)).queuePresent(queue, info);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetDeviceProcAddr(VkDevice device, const char* name);

// Ours for the calls this layer wraps; nullptr for the rest.
PFN_vkVoidFunction intercepted(const char* name) {
    struct Entry {
        const char* name;
        PFN_vkVoidFunction fn;
    };
    static const Entry entries[] = {
        {"vkGetDeviceProcAddr", reinterpret_cast<PFN_vkVoidFunction>(GetDeviceProcAddr)},
        {"vkDestroyDevice", reinterpret_cast<PFN_vkVoidFunction>(DestroyDevice)},
        {"vkQueueSubmit", reinterpret_cast<PFN_vkVoidFunction>(QueueSubmit)},
        {"vkAllocateMemory", reinterpret_cast<PFN_vkVoidFunction>(AllocateMemory)},
        {"vkAcquireNextImageKHR", reinterpret_cast<PFN_vkVoidFunction>(AcquireNextImage)},
        {"vkWaitForFences", reinterpret_cast<PFN_vkVoidFunction>(WaitForFences)},
        {"vkQueuePresentKHR", reinterpret_cast<PFN_vkVoidFunction>(QueuePresent)},
    };
    for (const Entry& e : entries)
        if (std::strcmp(e.name, name) == 0) return e.fn;
    return nullptr;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetDeviceProcAddr(VkDevice device, const char* name) {
    if (PFN_vkVoidFunction fn = intercepted(name)) return fn;
    return deviceNext(key(device)).getDeviceProcAddr(device, name);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetInstanceProcAddr(VkInstance instance, const char* name);

PFN_vkVoidFunction instanceIntercepted(const char* name) {
    if (std::strcmp(name, "vkGetInstanceProcAddr") == 0)
        return reinterpret_cast<PFN_vkVoidFunction>(GetInstanceProcAddr);
    if (std::strcmp(name, "vkCreateInstance") == 0)
        return reinterpret_cast<PFN_vkVoidFunction>(CreateInstance);
    if (std::strcmp(name, "vkDestroyInstance") == 0)
        return reinterpret_cast<PFN_vkVoidFunction>(DestroyInstance);
    if (std::strcmp(name, "vkCreateDevice") == 0)
        return reinterpret_cast<PFN_vkVoidFunction>(CreateDevice);
    return intercepted(name);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetInstanceProcAddr(VkInstance instance,
                                                             const char* name) {
    if (PFN_vkVoidFunction fn = instanceIntercepted(name)) return fn;
    if (instance == VK_NULL_HANDLE) return nullptr;
    PFN_vkGetInstanceProcAddr next;
    {
        std::lock_guard lock(state().mutex);
        next = state().instances.at(key(instance)).getInstanceProcAddr;
    }
    return next(instance, name);
}

}  // namespace

// The loader's entry into the layer (interface version 2: the manifest names no functions).
extern "C" VKAPI_ATTR VkResult VKAPI_CALL
vkNegotiateLoaderLayerInterfaceVersion(VkNegotiateLayerInterface* interface) {
    if (interface->loaderLayerInterfaceVersion < 2) return VK_ERROR_INITIALIZATION_FAILED;
    interface->loaderLayerInterfaceVersion = 2;
    interface->pfnGetInstanceProcAddr = GetInstanceProcAddr;
    interface->pfnGetDeviceProcAddr = GetDeviceProcAddr;
    interface->pfnGetPhysicalDeviceProcAddr = nullptr;
    return VK_SUCCESS;
}
