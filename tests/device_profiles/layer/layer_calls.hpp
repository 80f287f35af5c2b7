// The calls the layer answers (declared from the Vulkan headers' own function types).
#pragma once

#include <type_traits>

#include "layer_state.hpp"

namespace device_profile {

#define DP_FUNCTION(name) std::remove_pointer_t<PFN_vk##name> name;
DP_INSTANCE_CALLS(DP_FUNCTION)
DP_SURFACE_CALLS(DP_FUNCTION)
DP_DEVICE_CALLS(DP_FUNCTION)
DP_SWAPCHAIN_CALLS(DP_FUNCTION)
DP_FUNCTION(CreateRenderPass2)
#undef DP_FUNCTION

// Emulated memory-type bits from the driver's, for a buffer or an image.
uint32_t emulatedTypeBits(uint32_t realBits, bool image);
// The driver's memory-type index for an emulated one.
uint32_t realMemoryType(const DeviceState& d, uint32_t emulated);
// The emulated device's format properties (the profile's, within lavapipe's).
VkFormatProperties emulatedFormat(VkPhysicalDevice physical, VkFormat format);
// The emulated device's limits.
VkPhysicalDeviceLimits emulatedLimits(VkPhysicalDevice physical);
// Unflushed writes to mapped non-coherent memory, checked before each submission.
bool checkFlushed(DeviceState& d, const char* call);

}  // namespace device_profile
