#include "present/presentation_choice.hpp"

#include <cstdlib>

#include "core/error.hpp"
#include "present/x11_image_present.hpp"
#include "vk/physical_device.hpp"

namespace crystals {

bool presentsX11Images(Presentation requested, const vk::GpuInfo& gpu, GLFWwindow* window) {
    switch (requested) {
        case Presentation::Swapchain:
            return false;
        case Presentation::X11Images:
            return true;
        case Presentation::Auto:
            break;
    }
    return gpu.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU && x11ServerLacksDri3(window);
}

std::string x11PlainBecause() {
    const char* value = std::getenv("CRYSTALS_X11_SHM");
    if (!value || std::string(value) == "1") return {};
    if (std::string(value) == "0") return "CRYSTALS_X11_SHM=0";
    throw Error("CRYSTALS_X11_SHM=\"" + std::string(value) +
                "\": expected 0 (X11 images with XPutImage) or 1 (MIT-SHM shared memory where "
                "the X server offers it, the default)");
}

std::string presentationText(Presentation requested, bool x11Images) {
    if (!x11Images) return "presentation: swapchain";
    return "presentation: X11 images (" +
           std::string(requested == Presentation::Auto ? "a CPU device on an X server without DRI3"
                                                       : "--present x11") +
           "; no vertical sync)";
}

}  // namespace crystals
