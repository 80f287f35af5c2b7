// What an image's usage and sample count need of the emulated device.
#pragma once

#include "profile.hpp"

namespace device_profile {

// The rule an image usage breaks with these format features, or nullptr.
const char* missingUsageFeature(VkFormatFeatureFlags features, VkImageUsageFlags usage);
// The sample counts the limits allow for an image of this format and usage.
VkSampleCountFlags allowedSamples(const VkPhysicalDeviceLimits& limits, VkFormat format,
                                  VkImageUsageFlags usage);

}  // namespace device_profile
