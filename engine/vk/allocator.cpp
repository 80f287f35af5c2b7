#include "vk/allocator.hpp"

#include <algorithm>
#include <cstddef>
#include <optional>
#include <utility>

#include "vk/huge_pages.hpp"
#include "vk/memory_block.hpp"

namespace crystals::vk {

namespace {

// Large enough that a frame's targets and buffers take a few blocks at 1280x720, small enough
// that a block's unused part stays a small share of a heap. 16 MiB is above the best-practices
// layer's thresholds (256 KiB for an allocation, 1 MiB for one a single resource fills).
constexpr VkDeviceSize kBlockSize = VkDeviceSize{16} << 20;

VkDeviceSize alignUp(VkDeviceSize value, VkDeviceSize alignment) {
    return (value + alignment - 1) / alignment * alignment;
}

}  // namespace

Allocation::Allocation(Allocation&& other) noexcept
    : owner_(std::exchange(other.owner_, nullptr)),
      block_(std::exchange(other.block_, nullptr)),
      offset_(other.offset_),
      size_(other.size_) {}

Allocation& Allocation::operator=(Allocation&& other) noexcept {
    if (this != &other) {
        reset();
        owner_ = std::exchange(other.owner_, nullptr);
        block_ = std::exchange(other.block_, nullptr);
        offset_ = other.offset_;
        size_ = other.size_;
    }
    return *this;
}

void Allocation::reset() noexcept {
    if (block_) owner_->release(block_, offset_, size_);
    owner_ = nullptr;
    block_ = nullptr;
}

VkDeviceMemory Allocation::memory() const {
    return block_ ? block_->memory() : VK_NULL_HANDLE;
}

void* Allocation::mapped() const {
    if (!block_ || !block_->mapped()) return nullptr;
    return static_cast<std::byte*>(block_->mapped()) + offset_;
}

Allocator::Allocator(VkDevice device, const VkPhysicalDeviceMemoryProperties& memory,
                     const VkPhysicalDeviceLimits& limits, bool processMemory)
    : device_(device),
      memory_(memory),
      atom_(std::max<VkDeviceSize>(limits.nonCoherentAtomSize, 1)),
      processMemory_(processMemory) {}

Allocator::~Allocator() = default;

VkDeviceSize Allocator::blockSize(uint32_t type) const {
    const VkDeviceSize heap = memory_.memoryHeaps[memory_.memoryTypes[type].heapIndex].size;
    return std::min(kBlockSize, std::max<VkDeviceSize>(heap / 8, 1));
}

size_t Allocator::blockCount() const {
    const std::lock_guard lock(mutex_);
    return blocks_.size();
}

Allocator::Block& Allocator::newBlock(VkDeviceSize minimum, uint32_t type, ResourceKind kind) {
    const bool own = minimum > blockSize(type) / 2;
    const VkDeviceSize size = own ? minimum : blockSize(type);
    const bool visible =
        (memory_.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) != 0;
    auto block = std::make_unique<MemoryBlock>(device_, type, size, visible);
    return blocks_.emplace_back(Block{std::move(block), kind, own});
}

Allocation Allocator::allocate(const VkMemoryRequirements& requirements, uint32_t type,
                               ResourceKind kind) {
    const bool visible =
        (memory_.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) != 0;
    // Host-visible ranges on whole atoms: a flush or invalidate of one never touches another.
    const VkDeviceSize alignment =
        visible ? std::max(requirements.alignment, atom_) : requirements.alignment;
    const VkDeviceSize size = visible ? alignUp(requirements.size, atom_) : requirements.size;

    const std::lock_guard lock(mutex_);
    MemoryBlock* block = nullptr;
    std::optional<VkDeviceSize> offset;
    // A large resource never goes into a shared block, even where one has room for it: it
    // would hold the block's memory once its neighbours are gone.
    const bool large = size > blockSize(type) / 2;
    for (Block& b : blocks_) {
        if (large) break;
        if (b.own || b.kind != kind || b.memory->type() != type) continue;
        offset = b.memory->take(size, alignment);
        if (offset) {
            block = b.memory.get();
            break;
        }
    }
    if (!block) {
        block = newBlock(size, type, kind).memory.get();
        offset = block->take(size, alignment);  // a fresh block starts aligned
    }
    // The resource's range, as its own allocation was before: its first writes fault 2 MiB at
    // a time, and a small resource's neighbours are not made huge for it.
    if (processMemory_ && block->mapped())
        adviseHugePages(static_cast<std::byte*>(block->mapped()) + *offset, size);
    return Allocation(this, block, *offset, size);
}

void Allocator::release(MemoryBlock* block, VkDeviceSize offset, VkDeviceSize size) noexcept {
    const std::lock_guard lock(mutex_);
    const MemoryBlock::Range free = block->give(offset, size);
    // A CPU device's block that stays: the pages no resource uses go back to the kernel.
    if (processMemory_ && block->mapped())
        givePagesBack(static_cast<std::byte*>(block->mapped()) + free.offset, free.size);
    if (!block->empty()) return;
    const auto found = std::find_if(blocks_.begin(), blocks_.end(),
                                    [&](const Block& b) { return b.memory.get() == block; });
    // One empty shared block of each type and kind stays for the next resource: a target
    // recreated on resize takes the range its predecessor gave back.
    const bool spare =
        !found->own && std::none_of(blocks_.begin(), blocks_.end(), [&](const Block& b) {
            return &b != &*found && !b.own && b.kind == found->kind &&
                   b.memory->type() == block->type() && b.memory->empty();
        });
    if (!spare) blocks_.erase(found);
}

}  // namespace crystals::vk
