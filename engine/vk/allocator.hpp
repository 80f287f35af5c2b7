// Device memory for buffers and images, placed side by side in a few large blocks per memory
// type (vk/memory_block.hpp) instead of one vkAllocateMemory each: drivers are slow to allocate,
// may allow as few as 4096 allocations, and the best-practices layer reports every small one.
// A resource larger than half a block gets a block of its own. Buffers and images never share
// a block, so bufferImageGranularity never lies between neighbours. Blocks of host-visible
// types are mapped once, for as long as they live; on a CPU device (lavapipe) their pages are
// the process's own: advised to be huge for each resource, given back to the kernel when its
// range is (vk/huge_pages.hpp).
#pragma once

#include <memory>
#include <mutex>
#include <vector>

#include "core/non_copyable.hpp"
#include "vk/loader.hpp"

namespace crystals::vk {

class Allocator;
class MemoryBlock;

// What a resource is, for the block it goes to: a buffer or a linear image (Buffer), or an
// image of optimal tiling (Image).
enum class ResourceKind { Buffer, Image };

// A range of a block, owned: given back to its block when destroyed or replaced (destroy the
// resource bound to it first). An empty block is freed, but for one kept per memory type and
// kind, which the next resource (a target recreated on resize) reuses.
class Allocation : NonCopyable {
  public:
    Allocation() = default;
    Allocation(Allocation&& other) noexcept;
    Allocation& operator=(Allocation&& other) noexcept;
    ~Allocation() { reset(); }

    void reset() noexcept;
    VkDeviceMemory memory() const;
    VkDeviceSize offset() const { return offset_; }
    VkDeviceSize size() const { return size_; }
    // The range's first byte in the host's address space; nullptr unless host-visible.
    void* mapped() const;
    explicit operator bool() const { return block_ != nullptr; }

  private:
    friend class Allocator;
    Allocation(Allocator* owner, MemoryBlock* block, VkDeviceSize offset, VkDeviceSize size)
        : owner_(owner), block_(block), offset_(offset), size_(size) {}

    Allocator* owner_ = nullptr;
    MemoryBlock* block_ = nullptr;
    VkDeviceSize offset_ = 0;
    VkDeviceSize size_ = 0;
};

class Allocator : NonMovable {
  public:
    // `processMemory`: the device's memory is the process's own (a CPU device).
    Allocator(VkDevice device, const VkPhysicalDeviceMemoryProperties& memory,
              const VkPhysicalDeviceLimits& limits, bool processMemory);
    ~Allocator();

    // `requirements.size` bytes of memory type `type` at the required alignment.
    Allocation allocate(const VkMemoryRequirements& requirements, uint32_t type, ResourceKind kind);

    // The blocks held now (vkAllocateMemory calls not yet freed), for tests and logs.
    size_t blockCount() const;
    // The size of a shared block of memory type `type`.
    VkDeviceSize blockSize(uint32_t type) const;

  private:
    friend class Allocation;
    struct Block {
        std::unique_ptr<MemoryBlock> memory;
        ResourceKind kind;
        bool own;  // made for one resource larger than half a block
    };
    void release(MemoryBlock* block, VkDeviceSize offset, VkDeviceSize size) noexcept;
    Block& newBlock(VkDeviceSize minimum, uint32_t type, ResourceKind kind);

    VkDevice device_;
    VkPhysicalDeviceMemoryProperties memory_;
    VkDeviceSize atom_;  // nonCoherentAtomSize: host-visible ranges start and end on it
    bool processMemory_;
    mutable std::mutex mutex_;  // resources may come and go on more than one thread
    std::vector<Block> blocks_;
};

}  // namespace crystals::vk
