#include "vk/loader.hpp"

#include "core/error.hpp"

namespace crystals::vk {

void loadLoader() {
    if (vkGetInstanceProcAddr) return;
    // volk keeps the library open for the life of the process: the loader is never unloaded.
    if (volkInitialize() != VK_SUCCESS) {
        throw Error(
            "no Vulkan loader found (libvulkan.so.1): install the libvulkan1 package, and a "
            "driver such as mesa-vulkan-drivers (lavapipe)");
    }
}

}  // namespace crystals::vk
