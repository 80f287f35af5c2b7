// An instance through VK_LAYER_CRYSTALS_device_profile (with the validation layer above it
// when asked) on real lavapipe, and a device on it: the direct Vulkan calls of
// device_profiles_layer_test. CRYSTALS_DEVICE_PROFILE and XDG_DATA_HOME come from ctest.
#pragma once

#define VK_ENABLE_BETA_EXTENSIONS
#include <gtest/gtest.h>
#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "core/non_copyable.hpp"

namespace crystals::test {

struct LayerInstance : NonMovable {
    explicit LayerInstance(bool validation);
    ~LayerInstance();

    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    std::vector<std::string> messages;  // validation's, warnings and errors
};

// vkCreateDevice with these extensions and features and one queue of family 0.
VkResult createDevice(VkPhysicalDevice physical, std::vector<const char*> extensions,
                      const VkPhysicalDeviceFeatures& features, VkDevice* device);

struct LayerDevice {
    explicit LayerDevice(bool validation = false);
    ~LayerDevice();
    LayerInstance instance;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;

    VkDeviceMemory allocate(uint32_t type, VkDeviceSize size);
    VkBuffer buffer(VkDeviceSize size, VkDeviceMemory memory);
    // Submits an empty command buffer and waits: what vkQueueSubmit answers.
    VkResult submit();
};

// The layer's lines on stderr while `call` ran, and its result.
template <typename Call>
std::string layerStderr(Call&& call) {
    testing::internal::CaptureStderr();
    call();
    return testing::internal::GetCapturedStderr();
}

// Whether `text` (a layer's or validation's lines) holds `part`.
inline bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// `call` (a Vulkan call through the layer) returns `expected`, and the layer's lines meanwhile
// hold `message`.
template <typename Call>
void expectRefused(Call&& call, VkResult expected, const std::string& message) {
    VkResult r = VK_SUCCESS;
    const std::string err = layerStderr([&] { r = call(); });
    EXPECT_EQ(r, expected);
    EXPECT_TRUE(has(err, message)) << err;
}

}  // namespace crystals::test
