#include "vk/loader.hpp"

#include <dlfcn.h>

#include <string>

#include "core/error.hpp"

#define CRYSTALS_VK_DEFINE(name) PFN_##name name = nullptr;
#define CRYSTALS_VK_GLOBAL CRYSTALS_VK_DEFINE
#define CRYSTALS_VK_INSTANCE CRYSTALS_VK_DEFINE
#define CRYSTALS_VK_INSTANCE_OPTIONAL CRYSTALS_VK_DEFINE
#define CRYSTALS_VK_DEVICE CRYSTALS_VK_DEFINE
#define CRYSTALS_VK_DEVICE_OPTIONAL CRYSTALS_VK_DEFINE
PFN_vkGetInstanceProcAddr vkGetInstanceProcAddr = nullptr;
#include "vk/functions.inl"
#undef CRYSTALS_VK_DEFINE

namespace crystals::vk {
namespace {

[[noreturn]] void missingEntryPoint(const char* name) {
    throw Error(std::string("Vulkan entry point ") + name + " is missing from the driver");
}

}  // namespace

void loadLoader() {
    if (vkGetInstanceProcAddr) return;
    // The handle stays open for the life of the process: the loader is never unloaded.
    void* library = dlopen("libvulkan.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        throw Error(
            "no Vulkan loader found (libvulkan.so.1): install the libvulkan1 package, and a "
            "driver such as mesa-vulkan-drivers (lavapipe)");
    }
    vkGetInstanceProcAddr =
        reinterpret_cast<PFN_vkGetInstanceProcAddr>(dlsym(library, "vkGetInstanceProcAddr"));
    if (!vkGetInstanceProcAddr) missingEntryPoint("vkGetInstanceProcAddr");
#define CRYSTALS_VK_GLOBAL(name)                                                       \
    name = reinterpret_cast<PFN_##name>(vkGetInstanceProcAddr(VK_NULL_HANDLE, #name)); \
    if (!name) missingEntryPoint(#name);
#include "vk/functions.inl"
}

void loadInstanceFunctions(VkInstance instance) {
#define CRYSTALS_VK_INSTANCE(name)                                               \
    name = reinterpret_cast<PFN_##name>(vkGetInstanceProcAddr(instance, #name)); \
    if (!name) missingEntryPoint(#name);
#define CRYSTALS_VK_INSTANCE_OPTIONAL(name) \
    name = reinterpret_cast<PFN_##name>(vkGetInstanceProcAddr(instance, #name));
#include "vk/functions.inl"
}

void loadDeviceFunctions(VkDevice device) {
#define CRYSTALS_VK_DEVICE(name)                                             \
    name = reinterpret_cast<PFN_##name>(vkGetDeviceProcAddr(device, #name)); \
    if (!name) missingEntryPoint(#name);
#define CRYSTALS_VK_DEVICE_OPTIONAL(name) \
    name = reinterpret_cast<PFN_##name>(vkGetDeviceProcAddr(device, #name));
#include "vk/functions.inl"
}

}  // namespace crystals::vk
