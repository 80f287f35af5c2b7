// VK_CHECK: always on, in every build. A failing call throws crystals::Error carrying the
// call's text, file:line and the VkResult's name. Expected non-success codes (OUT_OF_DATE,
// SUBOPTIMAL, TIMEOUT) are handled where they occur, not here. VK_CHECK_LOG is for
// destructors, where throwing is wrong: it logs the same message as an error instead.
#pragma once

#include <string>

#include "vk/loader.hpp"

namespace crystals {
class Log;
}

namespace crystals::vk {

// "VK_ERROR_DEVICE_LOST"; a code without a name here prints as its number ("VkResult -13").
std::string resultName(VkResult result);
[[noreturn]] void throwResult(const char* call, VkResult result, const char* file, int line);
void logResult(const Log& log, const char* call, VkResult result, const char* file,
               int line) noexcept;

}  // namespace crystals::vk

#define VK_CHECK(call)                                                                \
    do {                                                                              \
        VkResult crystals_result_ = (call);                                           \
        if (crystals_result_ != VK_SUCCESS)                                           \
            ::crystals::vk::throwResult(#call, crystals_result_, __FILE__, __LINE__); \
    } while (false)

#define VK_CHECK_LOG(log, call)                                                            \
    do {                                                                                   \
        VkResult crystals_result_ = (call);                                                \
        if (crystals_result_ != VK_SUCCESS)                                                \
            ::crystals::vk::logResult((log), #call, crystals_result_, __FILE__, __LINE__); \
    } while (false)
