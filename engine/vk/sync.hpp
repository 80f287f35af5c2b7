// Fences and semaphores, owned by RAII handles.
#pragma once

#include "vk/device.hpp"
#include "vk/handle.hpp"

namespace crystals::vk {

UniqueFence createFence(const Device& device, bool signaled);
UniqueSemaphore createSemaphore(const Device& device);

}  // namespace crystals::vk
