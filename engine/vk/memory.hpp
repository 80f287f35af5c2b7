// Buffers and images, their memory placed by the device's allocator (vk/allocator.hpp), and
// the staging upload used at start-up.
#pragma once

#include <span>
#include <utility>

#include "vk/allocator.hpp"
#include "vk/device.hpp"
#include "vk/handle.hpp"

namespace crystals::vk {

// Move assignment replaces the handles in reverse order too: the old buffer or image is
// destroyed before its memory is given back (members assigned in order gave the memory back
// first, which validation reports once the range is bound again).
struct Buffer {
    Allocation memory;  // declared first: given back after the buffer is destroyed
    UniqueBuffer buffer;
    VkDeviceSize size = 0;
    void* mapped = nullptr;  // host-visible buffers stay mapped as long as they live

    Buffer() = default;
    Buffer(Buffer&&) = default;
    Buffer& operator=(Buffer&& other) noexcept {
        buffer = std::move(other.buffer);
        memory = std::move(other.memory);
        size = other.size;
        mapped = other.mapped;
        return *this;
    }
};

enum class HostAccess { None, Write, Read };

// HostAccess::Write picks HOST_VISIBLE|HOST_COHERENT memory; Read also prefers HOST_CACHED.
Buffer createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage,
                    HostAccess host);

struct ImageDesc {
    VkFormat format;
    VkExtent2D extent;
    VkImageUsageFlags usage;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    uint32_t mipLevels = 1;
    bool cube = false;  // six layers viewed as a cube map
    // Linear tiling in host-visible memory, mapped: the host reads the pixels in place (in the
    // GENERAL layout, after a barrier to the host). Only where the device renders into the
    // host's own memory (a CPU device); the caller checks that the format allows it.
    bool hostRead = false;
};

struct Image {
    Allocation memory;
    UniqueImage image;
    UniqueImageView view;
    ImageDesc desc{};
    // desc.hostRead: the first byte of level 0 and the distance between its rows (written by
    // the host too, where render/passes/host_sky_frames draws the sky).
    uint8_t* mapped = nullptr;
    VkDeviceSize rowPitch = 0;

    Image() = default;
    Image(Image&&) = default;
    Image& operator=(Image&& other) noexcept {
        view = std::move(other.view);
        image = std::move(other.image);
        memory = std::move(other.memory);
        desc = other.desc;
        mapped = other.mapped;
        rowPitch = other.rowPitch;
        return *this;
    }
};

Image createImage(const Device& device, const ImageDesc& desc);

// Where the host reads one level of one layer of a desc.hostRead image (its first texel and the
// distance between its rows), by vkGetImageSubresourceLayout.
struct HostTexels {
    uint8_t* data = nullptr;
    VkDeviceSize rowPitch = 0;
};
HostTexels hostTexels(const Device& device, const Image& image, uint32_t level, uint32_t layer);

// A device-local buffer filled through a staging copy, waited for before returning.
class CommandPool;
Buffer createDeviceBuffer(const Device& device, CommandPool& pool, VkBufferUsageFlags usage,
                          std::span<const std::byte> data);

}  // namespace crystals::vk
