#include "vk/memory.hpp"

#include <cstring>

#include "vk/check.hpp"
#include "vk/commands.hpp"

namespace crystals::vk {

namespace {

// Device-local memory for HostAccess::None; host-visible coherent memory otherwise, cached when
// the host reads it back and the device offers it (reading uncached memory is slow on discrete
// GPUs).
uint32_t hostMemoryType(const Device& device, uint32_t typeBits, HostAccess host) {
    if (host == HostAccess::None)
        return device.memoryType(typeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    const VkMemoryPropertyFlags visible =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    if (host == HostAccess::Read) {
        const VkMemoryPropertyFlags cached = visible | VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
        for (uint32_t i = 0; i < device.memory().memoryTypeCount; ++i) {
            if ((typeBits & (1u << i)) &&
                (device.memory().memoryTypes[i].propertyFlags & cached) == cached)
                return i;
        }
    }
    return device.memoryType(typeBits, visible);
}

// Device-local memory; lazily allocated where the device has it (tile-based GPUs: memory that
// a transient attachment, never stored, need not be backed by).
uint32_t imageMemoryType(const Device& device, uint32_t typeBits, VkImageUsageFlags usage) {
    const VkMemoryPropertyFlags lazy =
        VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_LAZILY_ALLOCATED_BIT;
    if (usage & VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT)
        for (uint32_t i = 0; i < device.memory().memoryTypeCount; ++i)
            if ((typeBits & (1u << i)) &&
                (device.memory().memoryTypes[i].propertyFlags & lazy) == lazy)
                return i;
    return device.memoryType(typeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
}

}  // namespace

Buffer createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage,
                    HostAccess host) {
    Buffer out;
    out.size = size;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer buffer;
    VK_CHECK(vkCreateBuffer(device, &info, nullptr, &buffer));
    out.buffer = UniqueBuffer(device, buffer);

    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device, buffer, &req);
    out.memory = device.allocator().allocate(req, hostMemoryType(device, req.memoryTypeBits, host),
                                             ResourceKind::Buffer);
    VK_CHECK(vkBindBufferMemory(device, buffer, out.memory.memory(), out.memory.offset()));
    // Host-visible memory is mapped by its block for as long as the block lives.
    if (host != HostAccess::None) out.mapped = out.memory.mapped();
    return out;
}

HostTexels hostTexels(const Device& device, const Image& image, uint32_t level, uint32_t layer) {
    const VkImageSubresource subresource{image.desc.aspect, level, layer};
    VkSubresourceLayout layout;
    vkGetImageSubresourceLayout(device, image.image, &subresource, &layout);
    return {static_cast<uint8_t*>(image.memory.mapped()) + layout.offset, layout.rowPitch};
}

Image createImage(const Device& device, const ImageDesc& desc) {
    Image out;
    out.desc = desc;
    const uint32_t layers = desc.cube ? 6 : 1;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.flags = desc.cube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0;
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = desc.format;
    info.extent = {desc.extent.width, desc.extent.height, 1};
    info.mipLevels = desc.mipLevels;
    info.arrayLayers = layers;
    info.samples = desc.samples;
    info.tiling = desc.hostRead ? VK_IMAGE_TILING_LINEAR : VK_IMAGE_TILING_OPTIMAL;
    info.usage = desc.usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage image;
    VK_CHECK(vkCreateImage(device, &info, nullptr, &image));
    out.image = UniqueImage(device, image);

    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device, image, &req);
    // A linear image is placed beside buffers, the other linear resources.
    out.memory = device.allocator().allocate(
        req,
        desc.hostRead ? hostMemoryType(device, req.memoryTypeBits, HostAccess::Read)
                      : imageMemoryType(device, req.memoryTypeBits, desc.usage),
        desc.hostRead ? ResourceKind::Buffer : ResourceKind::Image);
    VK_CHECK(vkBindImageMemory(device, image, out.memory.memory(), out.memory.offset()));
    if (desc.hostRead) {
        const HostTexels level0 = hostTexels(device, out, 0, 0);
        out.mapped = level0.data;
        out.rowPitch = level0.rowPitch;
    }

    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = image;
    view.viewType = desc.cube ? VK_IMAGE_VIEW_TYPE_CUBE : VK_IMAGE_VIEW_TYPE_2D;
    view.format = desc.format;
    view.subresourceRange = {desc.aspect, 0, desc.mipLevels, 0, layers};
    VkImageView handle;
    VK_CHECK(vkCreateImageView(device, &view, nullptr, &handle));
    out.view = UniqueImageView(device, handle);
    return out;
}

Buffer createDeviceBuffer(const Device& device, CommandPool& pool, VkBufferUsageFlags usage,
                          std::span<const std::byte> data) {
    Buffer staging =
        createBuffer(device, data.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, HostAccess::Write);
    std::memcpy(staging.mapped, data.data(), data.size());
    Buffer out = createBuffer(device, data.size(), usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              HostAccess::None);
    pool.submitAndWait([&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, 0, data.size()};
        vkCmdCopyBuffer(cmd, staging.buffer, out.buffer, 1, &region);
    });
    return out;
}

}  // namespace crystals::vk
