// The allocator (engine/vk/allocator) on lavapipe under the Khronos validation layer: buffers
// and images placed side by side in shared blocks at their alignment, buffers and images in
// blocks apart, a range given back reused, a large resource in a block of its own, mapped
// pointers that keep to their ranges, and no validation message throughout.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/log.hpp"
#include "support/lavapipe_device.hpp"
#include "vk/device.hpp"
#include "vk/instance.hpp"
#include "vk/memory.hpp"
#include "vk/physical_device.hpp"

namespace {

using namespace crystals;

class Allocator : public test::LavapipeTest {
  protected:
    vk::Buffer buffer(VkDeviceSize size, vk::HostAccess host = vk::HostAccess::Write) {
        return vk::createBuffer(engine_.device, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, host);
    }
    vk::Image image(uint32_t side) {
        return vk::createImage(
            engine_.device, {VK_FORMAT_R8G8B8A8_UNORM, {side, side}, VK_IMAGE_USAGE_SAMPLED_BIT});
    }
    size_t blocks() const { return engine_.device.allocator().blockCount(); }
    VkDeviceSize blockSize() const {
        return engine_.device.allocator().blockSize(0);  // lavapipe has one memory type
    }
};

TEST_F(Allocator, SmallBuffersShareOneBlockWithoutOverlapping) {
    std::vector<vk::Buffer> buffers;
    for (VkDeviceSize size : {100, 4096, 3, 65536, 1000, 1}) buffers.push_back(buffer(size));
    EXPECT_EQ(blocks(), 1u);
    for (size_t i = 0; i < buffers.size(); ++i) {
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(engine_.device, buffers[i].buffer, &req);
        EXPECT_EQ(buffers[i].memory.memory(), buffers[0].memory.memory());
        EXPECT_EQ(buffers[i].memory.offset() % req.alignment, 0u) << i;
        EXPECT_GE(buffers[i].memory.size(), req.size) << i;
        for (size_t j = 0; j < i; ++j) {
            const auto& a = buffers[i].memory;
            const auto& b = buffers[j].memory;
            EXPECT_TRUE(a.offset() + a.size() <= b.offset() || b.offset() + b.size() <= a.offset())
                << i << " overlaps " << j;
        }
        // Each buffer writes its own range of the block's mapping.
        std::memset(buffers[i].mapped, int(i + 1), buffers[i].size);
    }
    for (size_t i = 0; i < buffers.size(); ++i) {
        const auto* bytes = static_cast<const unsigned char*>(buffers[i].mapped);
        for (VkDeviceSize k = 0; k < buffers[i].size; ++k)
            ASSERT_EQ(bytes[k], i + 1) << "buffer " << i << " byte " << k;
    }
}

TEST_F(Allocator, ARangeGivenBackServesTheNextResource) {
    vk::Buffer first = buffer(8192);
    vk::Buffer second = buffer(8192);
    const VkDeviceSize offset = first.memory.offset();
    first = vk::Buffer();
    const vk::Buffer third = buffer(8192);
    EXPECT_EQ(third.memory.offset(), offset);
    EXPECT_EQ(third.memory.memory(), second.memory.memory());
    EXPECT_EQ(blocks(), 1u);
}

TEST_F(Allocator, BuffersAndImagesNeverShareABlock) {
    const vk::Buffer b = buffer(4096, vk::HostAccess::None);
    const vk::Image i = image(64);
    EXPECT_NE(b.memory.memory(), i.memory.memory());
    EXPECT_EQ(blocks(), 2u);
    const vk::Image j = image(32);
    EXPECT_EQ(j.memory.memory(), i.memory.memory());
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(engine_.device, j.image, &req);
    EXPECT_EQ(j.memory.offset() % req.alignment, 0u);
    EXPECT_GE(j.memory.offset(), i.memory.offset() + i.memory.size());
}

TEST_F(Allocator, ALargeResourceHasABlockOfItsOwnFreedWithIt) {
    const vk::Buffer small = buffer(4096);
    {
        const vk::Buffer large = buffer(blockSize() / 2 + 1);
        EXPECT_NE(large.memory.memory(), small.memory.memory());
        EXPECT_EQ(large.memory.offset(), 0u);
        EXPECT_EQ(blocks(), 2u);
    }
    EXPECT_EQ(blocks(), 1u);
}

TEST_F(Allocator, OneEmptyBlockIsKeptForTheNextResource) {
    std::vector<vk::Buffer> full;
    // Two blocks' worth of quarter-block buffers.
    for (int i = 0; i < 8; ++i) full.push_back(buffer(blockSize() / 4 - 4096));
    EXPECT_EQ(blocks(), 2u);
    const VkDeviceMemory kept = full.front().memory.memory();
    full.clear();  // the first block empties first and stays; the second goes
    EXPECT_EQ(blocks(), 1u);
    const vk::Buffer next = buffer(4096);
    EXPECT_EQ(next.memory.memory(), kept);
    EXPECT_EQ(blocks(), 1u);
}

TEST_F(Allocator, AMovedBufferKeepsItsMappingAndItsRange) {
    vk::Buffer a = buffer(256);
    void* const mapped = a.mapped;
    std::memset(mapped, 7, 256);
    vk::Buffer b = std::move(a);
    EXPECT_EQ(b.mapped, mapped);
    EXPECT_FALSE(a.memory);
    vk::Buffer c = buffer(256);
    c = std::move(b);  // c's own range goes back, b's moves in
    EXPECT_EQ(c.mapped, mapped);
    EXPECT_EQ(static_cast<unsigned char*>(c.mapped)[255], 7);
}

}  // namespace
