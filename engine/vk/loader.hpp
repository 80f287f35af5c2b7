// The Vulkan loader, opened at run time so that a machine without it gets a clear message
// instead of the dynamic linker's. Entry points are global function pointers, as the loader's
// own prototypes would be, filled level by level: global, instance, device.
#pragma once

#include <vulkan/vulkan.h>  // VK_NO_PROTOTYPES is set for every engine target

#define CRYSTALS_VK_DECLARE(name) extern PFN_##name name;
#define CRYSTALS_VK_GLOBAL CRYSTALS_VK_DECLARE
#define CRYSTALS_VK_INSTANCE CRYSTALS_VK_DECLARE
#define CRYSTALS_VK_INSTANCE_OPTIONAL CRYSTALS_VK_DECLARE
#define CRYSTALS_VK_DEVICE CRYSTALS_VK_DECLARE
#define CRYSTALS_VK_DEVICE_OPTIONAL CRYSTALS_VK_DECLARE
extern PFN_vkGetInstanceProcAddr vkGetInstanceProcAddr;
#include "vk/functions.inl"
#undef CRYSTALS_VK_DECLARE

namespace crystals::vk {

// Opens libvulkan.so.1 (once; later calls do nothing). Throws crystals::Error naming the
// package that provides it when it is missing.
void loadLoader();
void loadInstanceFunctions(VkInstance instance);
void loadDeviceFunctions(VkDevice device);

}  // namespace crystals::vk
