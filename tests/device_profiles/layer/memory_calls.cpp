// Memory on the emulated device: its types are translated to lavapipe's one, allocations are
// counted against its heaps, only HOST_VISIBLE types map, and a type that is not HOST_COHERENT
// maps to a shadow copy that only vkFlushMappedMemoryRanges carries to the driver (and
// vkInvalidateMappedMemoryRanges back), so that a missing flush shows as it would on the device.
#include <algorithm>
#include <cstring>

#include "layer_calls.hpp"

namespace device_profile {
namespace {

std::string typeName(uint32_t index) {
    return "memory type " + std::to_string(index);
}

bool coherent(uint32_t type) {
    return profile().memory.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
}

VkDeviceSize atomSize(const DeviceState& d) {
    return emulatedLimits(d.physical).nonCoherentAtomSize;
}

// The range's rule for flush and invalidate (VUID-VkMappedMemoryRange-offset-00687, -size-01390).
bool checkRange(const DeviceState& d, const Allocation& a, const VkMappedMemoryRange& r,
                const char* call) {
    const VkDeviceSize atom = atomSize(d);
    if (r.offset % atom) {
        reject(call, "offset " + std::to_string(r.offset) +
                         " is not a multiple of nonCoherentAtomSize " + std::to_string(atom));
        return false;
    }
    if (r.size != VK_WHOLE_SIZE && r.size % atom && r.offset + r.size != a.size) {
        reject(call, "size " + std::to_string(r.size) +
                         " is not a multiple of nonCoherentAtomSize " + std::to_string(atom) +
                         " and does not end the allocation");
        return false;
    }
    return true;
}

// The part of a mapping a range covers, as offsets into the shadow.
std::pair<size_t, size_t> covered(const Mapping& m, const VkMappedMemoryRange& r) {
    const VkDeviceSize begin = std::max(r.offset, m.offset);
    const VkDeviceSize end = r.size == VK_WHOLE_SIZE
                                 ? m.offset + m.size
                                 : std::min(r.offset + r.size, m.offset + m.size);
    if (end <= begin) return {0, 0};
    return {size_t(begin - m.offset), size_t(end - begin)};
}

// A resource's memory requirements as the emulated device states them: its memory types.
void emulateTypeBits(const DeviceState& d, VkMemoryRequirements& req, bool image) {
    if (d.emulated) req.memoryTypeBits = emulatedTypeBits(req.memoryTypeBits, image);
}

}  // namespace

uint32_t emulatedTypeBits(uint32_t realBits, bool image) {
    if (!realBits) return 0;
    const uint32_t all = (1u << profile().memory.memoryTypeCount) - 1;
    return all & (image ? profile().imageMemoryTypes : profile().bufferMemoryTypes);
}

uint32_t realMemoryType(const DeviceState&, uint32_t) {
    return 0;  // lavapipe has one type: device-local, host-visible, coherent and cached
}

VkResult AllocateMemory(VkDevice device, const VkMemoryAllocateInfo* info,
                        const VkAllocationCallbacks* allocator, VkDeviceMemory* memory) {
    DeviceState& d = deviceState(key(device));
    if (!d.emulated) return d.next.AllocateMemory(device, info, allocator, memory);
    const VkPhysicalDeviceMemoryProperties& m = profile().memory;
    if (info->memoryTypeIndex >= m.memoryTypeCount) {
        reject("vkAllocateMemory", "memoryTypeIndex " + std::to_string(info->memoryTypeIndex) +
                                       " is not below memoryTypeCount " +
                                       std::to_string(m.memoryTypeCount));
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    }
    const uint32_t heap = m.memoryTypes[info->memoryTypeIndex].heapIndex;
    {
        std::lock_guard lock(state().mutex);
        if (d.heapUse[heap] + info->allocationSize > m.memoryHeaps[heap].size) {
            reject("vkAllocateMemory", "heap " + std::to_string(heap) + " of " +
                                           std::to_string(m.memoryHeaps[heap].size) +
                                           " bytes is full");
            return VK_ERROR_OUT_OF_DEVICE_MEMORY;
        }
    }
    VkMemoryAllocateInfo real = *info;
    real.memoryTypeIndex = realMemoryType(d, info->memoryTypeIndex);
    const VkResult r = d.next.AllocateMemory(device, &real, allocator, memory);
    if (r != VK_SUCCESS) return r;
    std::lock_guard lock(state().mutex);
    d.heapUse[heap] += info->allocationSize;
    d.memory[*memory] = Allocation{info->memoryTypeIndex, info->allocationSize, nullptr, false};
    return r;
}

void FreeMemory(VkDevice device, VkDeviceMemory memory, const VkAllocationCallbacks* allocator) {
    DeviceState& d = deviceState(key(device));
    if (d.emulated && memory) {
        std::lock_guard lock(state().mutex);
        auto found = d.memory.find(memory);
        if (found != d.memory.end()) {
            d.heapUse[profile().memory.memoryTypes[found->second.type].heapIndex] -=
                found->second.size;
            d.memory.erase(found);
        }
    }
    d.next.FreeMemory(device, memory, allocator);
}

VkResult MapMemory(VkDevice device, VkDeviceMemory memory, VkDeviceSize offset, VkDeviceSize size,
                   VkMemoryMapFlags flags, void** data) {
    DeviceState& d = deviceState(key(device));
    if (!d.emulated) return d.next.MapMemory(device, memory, offset, size, flags, data);
    std::lock_guard lock(state().mutex);
    Allocation& a = d.memory.at(memory);
    const VkMemoryPropertyFlags props = profile().memory.memoryTypes[a.type].propertyFlags;
    if (!(props & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)) {
        reject("vkMapMemory",
               typeName(a.type) + " is not HOST_VISIBLE (VUID-vkMapMemory-memory-00682)");
        return VK_ERROR_MEMORY_MAP_FAILED;
    }
    const VkResult r = d.next.MapMemory(device, memory, offset, size, flags, data);
    if (r != VK_SUCCESS) return r;
    a.mapped = true;
    if (coherent(a.type)) return r;
    auto m = std::make_unique<Mapping>();
    m->offset = offset;
    m->size = size == VK_WHOLE_SIZE ? a.size - offset : size;
    m->real = *data;
    const auto* bytes = static_cast<const unsigned char*>(*data);
    m->shadow.assign(bytes, bytes + m->size);
    m->synced = m->shadow;
    *data = m->shadow.data();
    a.mapping = std::move(m);
    return r;
}

void UnmapMemory(VkDevice device, VkDeviceMemory memory) {
    DeviceState& d = deviceState(key(device));
    if (d.emulated) {
        std::lock_guard lock(state().mutex);
        Allocation& a = d.memory.at(memory);
        if (a.mapping && a.mapping->shadow != a.mapping->synced)
            reject("vkUnmapMemory", typeName(a.type) +
                                        " is not HOST_COHERENT and was written since its last "
                                        "flush: unmapping does not flush");
        a.mapping.reset();
        a.mapped = false;
    }
    d.next.UnmapMemory(device, memory);
}

VkResult FlushMappedMemoryRanges(VkDevice device, uint32_t count,
                                 const VkMappedMemoryRange* ranges) {
    DeviceState& d = deviceState(key(device));
    if (!d.emulated) return d.next.FlushMappedMemoryRanges(device, count, ranges);
    std::lock_guard lock(state().mutex);
    for (uint32_t i = 0; i < count; ++i) {
        Allocation& a = d.memory.at(ranges[i].memory);
        if (!a.mapped) {
            reject("vkFlushMappedMemoryRanges", "the memory is not mapped");
            return VK_ERROR_VALIDATION_FAILED_EXT;
        }
        if (!checkRange(d, a, ranges[i], "vkFlushMappedMemoryRanges"))
            return VK_ERROR_VALIDATION_FAILED_EXT;
        if (!a.mapping) continue;
        Mapping& m = *a.mapping;
        const auto [at, n] = covered(m, ranges[i]);
        std::memcpy(static_cast<unsigned char*>(m.real) + at, m.shadow.data() + at, n);
        std::memcpy(m.synced.data() + at, m.shadow.data() + at, n);
    }
    return d.next.FlushMappedMemoryRanges(device, count, ranges);
}

VkResult InvalidateMappedMemoryRanges(VkDevice device, uint32_t count,
                                      const VkMappedMemoryRange* ranges) {
    DeviceState& d = deviceState(key(device));
    if (!d.emulated) return d.next.InvalidateMappedMemoryRanges(device, count, ranges);
    const VkResult r = d.next.InvalidateMappedMemoryRanges(device, count, ranges);
    std::lock_guard lock(state().mutex);
    for (uint32_t i = 0; i < count; ++i) {
        Allocation& a = d.memory.at(ranges[i].memory);
        if (!checkRange(d, a, ranges[i], "vkInvalidateMappedMemoryRanges"))
            return VK_ERROR_VALIDATION_FAILED_EXT;
        if (!a.mapping) continue;
        Mapping& m = *a.mapping;
        const auto [at, n] = covered(m, ranges[i]);
        std::memcpy(m.shadow.data() + at, static_cast<unsigned char*>(m.real) + at, n);
        std::memcpy(m.synced.data() + at, m.shadow.data() + at, n);
    }
    return r;
}

bool checkFlushed(DeviceState& d, const char* call) {
    std::lock_guard lock(state().mutex);
    for (auto& [memory, a] : d.memory)
        if (a.mapping && a.mapping->shadow != a.mapping->synced) {
            reject(call, typeName(a.type) +
                             " is not HOST_COHERENT and host writes to it were not flushed "
                             "(vkFlushMappedMemoryRanges) before the submission");
            return false;
        }
    return true;
}

void GetBufferMemoryRequirements(VkDevice device, VkBuffer buffer, VkMemoryRequirements* req) {
    DeviceState& d = deviceState(key(device));
    d.next.GetBufferMemoryRequirements(device, buffer, req);
    emulateTypeBits(d, *req, false);
}

void GetImageMemoryRequirements(VkDevice device, VkImage image, VkMemoryRequirements* req) {
    DeviceState& d = deviceState(key(device));
    d.next.GetImageMemoryRequirements(device, image, req);
    emulateTypeBits(d, *req, true);
}

void GetBufferMemoryRequirements2(VkDevice device, const VkBufferMemoryRequirementsInfo2* info,
                                  VkMemoryRequirements2* req) {
    DeviceState& d = deviceState(key(device));
    d.next.GetBufferMemoryRequirements2(device, info, req);
    emulateTypeBits(d, req->memoryRequirements, false);
}

void GetImageMemoryRequirements2(VkDevice device, const VkImageMemoryRequirementsInfo2* info,
                                 VkMemoryRequirements2* req) {
    DeviceState& d = deviceState(key(device));
    d.next.GetImageMemoryRequirements2(device, info, req);
    emulateTypeBits(d, req->memoryRequirements, true);
}

}  // namespace device_profile
