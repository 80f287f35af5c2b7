// Per-frame uniform data: one host-visible buffer split into a region per frame in flight;
// every draw copies its uniform block in and binds it with a dynamic offset.
#pragma once

#include <span>

#include "vk/memory.hpp"

namespace crystals {

class UniformRing {
  public:
    UniformRing(const vk::Device& device, VkDeviceSize bytesPerFrame, uint32_t frames);

    void beginFrame(uint32_t frame);
    // Copies `block` in and returns its dynamic offset. Throws when the frame's region is full.
    uint32_t push(std::span<const std::byte> block);
    VkBuffer buffer() const { return buffer_.buffer; }

  private:
    vk::Buffer buffer_;
    VkDeviceSize perFrame_, alignment_, begin_ = 0, cursor_ = 0;
};

}  // namespace crystals
