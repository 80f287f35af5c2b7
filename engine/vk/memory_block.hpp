// One VkDeviceMemory that resources are placed in side by side (vk/allocator.hpp): the free
// ranges, taken first fit at the asked alignment and merged with their neighbours when given
// back, so that a range freed by a resize serves the next resource that fits.
#pragma once

#include <map>
#include <optional>

#include "core/non_copyable.hpp"
#include "vk/handle.hpp"

namespace crystals::vk {

class MemoryBlock : NonMovable {
  public:
    // Allocates `size` bytes of memory type `type`, mapped for good when `map` (a host-visible
    // type: every resource placed in it finds its bytes at mapped() + offset).
    MemoryBlock(VkDevice device, uint32_t type, VkDeviceSize size, bool map);

    // The offset of `size` free bytes aligned to `alignment` (a power of two), now taken;
    // nullopt when no free range holds them.
    std::optional<VkDeviceSize> take(VkDeviceSize size, VkDeviceSize alignment);
    struct Range {
        VkDeviceSize offset, size;
    };
    // Returns what take() gave at `offset`; the free range it is now part of.
    Range give(VkDeviceSize offset, VkDeviceSize size);

    bool empty() const { return used_ == 0; }
    VkDeviceSize size() const { return size_; }
    uint32_t type() const { return type_; }
    VkDeviceMemory memory() const { return memory_; }
    void* mapped() const { return mapped_; }  // nullptr unless mapped

  private:
    UniqueMemory memory_;  // freeing the memory unmaps it
    uint32_t type_;
    VkDeviceSize size_;
    void* mapped_ = nullptr;
    VkDeviceSize used_ = 0;
    std::map<VkDeviceSize, VkDeviceSize> free_;  // offset -> size, no two adjacent
};

}  // namespace crystals::vk
