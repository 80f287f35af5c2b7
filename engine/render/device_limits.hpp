// What a device renders with: its sample counts and the largest target it can draw.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vk/device.hpp"

namespace crystals {

// The sample count to use for `requested` (a power of two; 1 = off): the smallest supported
// one not below it, or the largest supported one when the request is above them all.
VkSampleCountFlagBits chooseSampleCount(const vk::Device& device, uint32_t requested);
// The sample counts `device` renders with, ascending, and as "1, 2, 4".
std::vector<uint32_t> supportedSampleCountList(const vk::Device& device);
std::string supportedSampleCounts(const vk::Device& device);

// Throws crystals::Error ("WxH: DEVICE renders from 1x1 up to MxN") when the device cannot
// render that size.
void checkExtent(const vk::Device& device, VkExtent2D extent);

}  // namespace crystals
