// The device's pipeline cache, and the check of a cache's header (VkPipelineCacheHeaderVersionOne)
// before its data is handed to the driver: data written by another device, driver version
// or program is refused by us, not left to each driver's own checks.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "vk/handle.hpp"

namespace crystals::vk {

// The header's size in the data: headerSize, headerVersion, vendorID, deviceID (uint32 each,
// least significant byte first whatever the host's order) and the 16-byte pipelineCacheUUID.
inline constexpr size_t kPipelineCacheHeaderBytes = 16 + VK_UUID_SIZE;

// What is wrong with `data` as a cache for `device`, worded for a warning ("truncated: 20
// bytes, ..."); nullopt when its header is that of this device and driver.
std::optional<std::string> pipelineCacheProblem(std::span<const std::byte> data,
                                                const VkPhysicalDeviceProperties& device);

using UniquePipelineCache = DeviceHandle<VkPipelineCache, vkDestroyPipelineCache>;

class PipelineCache {
  public:
    // `initial`: data whose header pipelineCacheProblem accepted, or empty.
    PipelineCache(VkDevice device, std::span<const std::byte> initial);

    VkPipelineCache get() const { return cache_; }
    // Everything the cache holds now, as vkGetPipelineCacheData gives it.
    std::vector<std::byte> data() const;

  private:
    VkDevice device_;
    UniquePipelineCache cache_;
};

}  // namespace crystals::vk
