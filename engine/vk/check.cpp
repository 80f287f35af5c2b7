#include "vk/check.hpp"

#include <string>

#include "core/error.hpp"
#include "core/log.hpp"

namespace crystals::vk {

std::string resultName(VkResult result) {
    switch (result) {
#define CRYSTALS_RESULT(name) \
    case name:                \
        return #name;
        CRYSTALS_RESULT(VK_SUCCESS)
        CRYSTALS_RESULT(VK_NOT_READY)
        CRYSTALS_RESULT(VK_TIMEOUT)
        CRYSTALS_RESULT(VK_EVENT_SET)
        CRYSTALS_RESULT(VK_EVENT_RESET)
        CRYSTALS_RESULT(VK_INCOMPLETE)
        CRYSTALS_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
        CRYSTALS_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        CRYSTALS_RESULT(VK_ERROR_INITIALIZATION_FAILED)
        CRYSTALS_RESULT(VK_ERROR_DEVICE_LOST)
        CRYSTALS_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
        CRYSTALS_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
        CRYSTALS_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
        CRYSTALS_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
        CRYSTALS_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
        CRYSTALS_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
        CRYSTALS_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
        CRYSTALS_RESULT(VK_ERROR_FRAGMENTED_POOL)
        CRYSTALS_RESULT(VK_ERROR_UNKNOWN)
        CRYSTALS_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
        CRYSTALS_RESULT(VK_ERROR_INVALID_EXTERNAL_HANDLE)
        CRYSTALS_RESULT(VK_ERROR_FRAGMENTATION)
        CRYSTALS_RESULT(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
        CRYSTALS_RESULT(VK_ERROR_SURFACE_LOST_KHR)
        CRYSTALS_RESULT(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        CRYSTALS_RESULT(VK_SUBOPTIMAL_KHR)
        CRYSTALS_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
        CRYSTALS_RESULT(VK_ERROR_INCOMPATIBLE_DISPLAY_KHR)
        CRYSTALS_RESULT(VK_ERROR_VALIDATION_FAILED_EXT)
#undef CRYSTALS_RESULT
        default:
            return "VkResult " + std::to_string(result);
    }
}

namespace {

std::string failure(const char* call, VkResult result, const char* file, int line) {
    return std::string(call) + " failed with " + resultName(result) + " (" + file + ":" +
           std::to_string(line) + ")";
}

}  // namespace

void throwResult(const char* call, VkResult result, const char* file, int line) {
    throw Error(failure(call, result, file, line));
}

void logResult(const Log& log, const char* call, VkResult result, const char* file,
               int line) noexcept {
    try {
        log.error(failure(call, result, file, line));
    } catch (...) {  // out of memory for the message: nothing more can be said
    }
}

}  // namespace crystals::vk
