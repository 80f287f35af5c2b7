#include "vk/pipeline_cache.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "vk/check.hpp"

namespace crystals::vk {
namespace {

uint32_t littleEndian32(std::span<const std::byte> data, size_t offset) {
    uint32_t value = 0;
    for (size_t i = 0; i < 4; ++i)
        value |= uint32_t(std::to_integer<uint8_t>(data[offset + i])) << (8 * i);
    return value;
}

std::string hex(uint32_t value) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%x", value);
    return text;
}

std::string uuidText(const uint8_t* uuid) {
    std::string text;
    char byte[3];
    for (size_t i = 0; i < VK_UUID_SIZE; ++i) {
        std::snprintf(byte, sizeof byte, "%02x", uuid[i]);
        text += byte;
    }
    return text;
}

}  // namespace

std::optional<std::string> pipelineCacheProblem(std::span<const std::byte> data,
                                                const VkPhysicalDeviceProperties& device) {
    if (data.size() < kPipelineCacheHeaderBytes)
        return "truncated: " + std::to_string(data.size()) + " bytes, less than the " +
               std::to_string(kPipelineCacheHeaderBytes) + "-byte header";
    const uint32_t headerSize = littleEndian32(data, 0);
    const uint32_t version = littleEndian32(data, 4);
    if (headerSize < kPipelineCacheHeaderBytes)
        return "corrupt header: header size " + std::to_string(headerSize) +
               ", expected at least " + std::to_string(kPipelineCacheHeaderBytes);
    if (version != VK_PIPELINE_CACHE_HEADER_VERSION_ONE)
        return "corrupt header: header version " + std::to_string(version) + ", expected " +
               std::to_string(VK_PIPELINE_CACHE_HEADER_VERSION_ONE);
    if (data.size() < headerSize)
        return "truncated: " + std::to_string(data.size()) + " bytes, less than its " +
               std::to_string(headerSize) + "-byte header";
    const uint32_t vendor = littleEndian32(data, 8), deviceId = littleEndian32(data, 12);
    if (vendor != device.vendorID || deviceId != device.deviceID)
        return "written by another device: vendor " + hex(vendor) + ", device " + hex(deviceId) +
               "; this is vendor " + hex(device.vendorID) + ", device " + hex(device.deviceID);
    uint8_t uuid[VK_UUID_SIZE];
    std::memcpy(uuid, data.data() + 16, VK_UUID_SIZE);
    if (std::memcmp(uuid, device.pipelineCacheUUID, VK_UUID_SIZE) != 0)
        return "written by another driver: cache UUID " + uuidText(uuid) + ", this driver's " +
               uuidText(device.pipelineCacheUUID);
    return std::nullopt;
}

PipelineCache::PipelineCache(VkDevice device, std::span<const std::byte> initial)
    : device_(device) {
    VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    info.initialDataSize = initial.size();
    info.pInitialData = initial.empty() ? nullptr : initial.data();
    VkPipelineCache cache;
    VK_CHECK(vkCreatePipelineCache(device, &info, nullptr, &cache));
    cache_ = UniquePipelineCache(device, cache);
}

std::vector<std::byte> PipelineCache::data() const {
    // The size may grow between the two calls (a pipeline created meanwhile): VK_INCOMPLETE
    // then, and the query is made again.
    for (;;) {
        size_t size = 0;
        VK_CHECK(vkGetPipelineCacheData(device_, cache_, &size, nullptr));
        std::vector<std::byte> bytes(size);
        const VkResult result = vkGetPipelineCacheData(device_, cache_, &size, bytes.data());
        if (result == VK_INCOMPLETE) continue;
        if (result != VK_SUCCESS)
            throwResult("vkGetPipelineCacheData(device, cache, &size, data)", result, __FILE__,
                        __LINE__);
        bytes.resize(size);
        return bytes;
    }
}

}  // namespace crystals::vk
