#include "render/uniform_ring.hpp"

#include <cstring>

#include "core/error.hpp"

namespace crystals {

UniformRing::UniformRing(const vk::Device& device, VkDeviceSize bytesPerFrame, uint32_t frames)
    : buffer_(vk::createBuffer(device, bytesPerFrame * frames, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                               vk::HostAccess::Write)),
      perFrame_(bytesPerFrame),
      alignment_(
          std::max<VkDeviceSize>(16, device.properties().limits.minUniformBufferOffsetAlignment)) {}

void UniformRing::beginFrame(uint32_t frame) {
    begin_ = cursor_ = perFrame_ * frame;
}

uint32_t UniformRing::push(std::span<const std::byte> block) {
    VkDeviceSize offset = (cursor_ + alignment_ - 1) / alignment_ * alignment_;
    if (offset + block.size() > begin_ + perFrame_)
        throw Error("uniform ring: a frame's uniforms exceed " + std::to_string(perFrame_) +
                    " bytes");
    if (!block.empty())  // a program without loose uniforms has no block
        std::memcpy(static_cast<std::byte*>(buffer_.mapped) + offset, block.data(), block.size());
    cursor_ = offset + block.size();
    return static_cast<uint32_t>(offset);
}

}  // namespace crystals
