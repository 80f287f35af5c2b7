// The Vulkan entry points: volk's global function pointers (volk.h), filled level by level.
// The loader itself is opened at run time, so that a machine without it gets a clear message
// instead of the dynamic linker's.
#pragma once

#include <volk.h>  // VK_NO_PROTOTYPES is set for every engine target

namespace crystals::vk {

// Opens libvulkan.so.1 and loads the global entry points (once; later calls do nothing).
// Throws crystals::Error naming the packages that provide it when it is missing. The instance
// and device entry points follow with volkLoadInstanceOnly and volkLoadDevice.
void loadLoader();

}  // namespace crystals::vk
