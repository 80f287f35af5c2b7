// Pipeline caches on the emulated device: the header the driver writes (its vendor, device and
// pipelineCacheUUID) is the emulated device's on the way out, and the driver's again on the way
// in, so that a program keying and checking its cache file by the device sees one device.
#include <cstring>
#include <vector>

#include "layer_calls.hpp"

namespace device_profile {
namespace {

constexpr size_t kHeaderSize = 32;  // VkPipelineCacheHeaderVersionOne

void writeIdentity(unsigned char* header, const VkPhysicalDeviceProperties& p) {
    std::memcpy(header + 8, &p.vendorID, 4);
    std::memcpy(header + 12, &p.deviceID, 4);
    std::memcpy(header + 16, p.pipelineCacheUUID, VK_UUID_SIZE);
}

VkPhysicalDeviceProperties realProperties(VkPhysicalDevice physical) {
    VkPhysicalDeviceProperties p{};
    instanceNext(key(physical)).GetPhysicalDeviceProperties(physical, &p);
    return p;
}

}  // namespace

VkResult GetPipelineCacheData(VkDevice device, VkPipelineCache cache, size_t* size, void* data) {
    DeviceState& d = deviceState(key(device));
    const VkResult r = d.next.GetPipelineCacheData(device, cache, size, data);
    if (!d.emulated || !data || r != VK_SUCCESS || *size < kHeaderSize) return r;
    VkPhysicalDeviceProperties emulated{};
    GetPhysicalDeviceProperties(d.physical, &emulated);
    writeIdentity(static_cast<unsigned char*>(data), emulated);
    return r;
}

VkResult CreatePipelineCache(VkDevice device, const VkPipelineCacheCreateInfo* info,
                             const VkAllocationCallbacks* allocator, VkPipelineCache* cache) {
    DeviceState& d = deviceState(key(device));
    if (!d.emulated || info->initialDataSize < kHeaderSize)
        return d.next.CreatePipelineCache(device, info, allocator, cache);
    std::vector<unsigned char> data(
        static_cast<const unsigned char*>(info->pInitialData),
        static_cast<const unsigned char*>(info->pInitialData) + info->initialDataSize);
    VkPhysicalDeviceProperties emulated{};
    GetPhysicalDeviceProperties(d.physical, &emulated);
    std::vector<unsigned char> expected(kHeaderSize);
    writeIdentity(expected.data(), emulated);
    // Only the emulated device's own data goes back to the driver's identity; anything else
    // reaches the driver as it is (which then ignores it, as the specification requires).
    if (std::memcmp(data.data() + 8, expected.data() + 8, 24) == 0)
        writeIdentity(data.data(), realProperties(d.physical));
    VkPipelineCacheCreateInfo real = *info;
    real.pInitialData = data.data();
    return d.next.CreatePipelineCache(device, &real, allocator, cache);
}

}  // namespace device_profile
