#include "vk/memory_block.hpp"

#include <iterator>

#include "vk/check.hpp"

namespace crystals::vk {

MemoryBlock::MemoryBlock(VkDevice device, uint32_t type, VkDeviceSize size, bool map)
    : type_(type), size_(size) {
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = size;
    alloc.memoryTypeIndex = type;
    VkDeviceMemory memory;
    VK_CHECK(vkAllocateMemory(device, &alloc, nullptr, &memory));
    memory_ = UniqueMemory(device, memory);
    if (map) VK_CHECK(vkMapMemory(device, memory, 0, VK_WHOLE_SIZE, 0, &mapped_));
    free_.emplace(0, size);
}

std::optional<VkDeviceSize> MemoryBlock::take(VkDeviceSize size, VkDeviceSize alignment) {
    for (auto range = free_.begin(); range != free_.end(); ++range) {
        const auto [begin, length] = *range;
        const VkDeviceSize aligned = (begin + alignment - 1) & ~(alignment - 1);
        if (aligned - begin + size > length) continue;
        free_.erase(range);
        // What the alignment skipped and what the resource leaves stay free.
        if (aligned > begin) free_.emplace(begin, aligned - begin);
        const VkDeviceSize end = aligned + size;
        if (begin + length > end) free_.emplace(end, begin + length - end);
        used_ += size;
        return aligned;
    }
    return std::nullopt;
}

MemoryBlock::Range MemoryBlock::give(VkDeviceSize offset, VkDeviceSize size) {
    used_ -= size;
    auto next = free_.lower_bound(offset);
    // Merged with the free range that ends where it starts and the one that starts where it
    // ends: the free ranges stay as few and as long as they can be.
    if (next != free_.begin()) {
        auto before = std::prev(next);
        if (before->first + before->second == offset) {
            offset = before->first;
            size += before->second;
            free_.erase(before);
        }
    }
    if (next != free_.end() && offset + size == next->first) {
        size += next->second;
        free_.erase(next);
    }
    free_.emplace(offset, size);
    return {offset, size};
}

}  // namespace crystals::vk
