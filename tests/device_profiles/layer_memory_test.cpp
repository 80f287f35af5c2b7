// The device-profile layer's memory: types translated to the driver's, mapping only what is host
// visible, heaps no larger than their size, non-coherent writes flushed before a submission.
#include <cstring>

#include "layer_fixture.hpp"

namespace t = crystals::test;

namespace {

using crystals::test::has;

TEST(Memory, TypesAreTranslatedToTheDriversOne) {
    t::LayerDevice d;
    const VkDeviceMemory memory = d.allocate(3, 4096);  // lavapipe has one type, index 0
    const VkBuffer buffer = d.buffer(4096, memory);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(d.device, buffer, &req);
    EXPECT_EQ(req.memoryTypeBits, 0xfu);
    vkDestroyBuffer(d.device, buffer, nullptr);
    vkFreeMemory(d.device, memory, nullptr);
}

TEST(Memory, MappingATypeThatIsNotHostVisibleFails) {
    t::LayerDevice d;
    const VkDeviceMemory memory = d.allocate(0, 4096);
    void* data = nullptr;
    t::expectRefused([&] { return vkMapMemory(d.device, memory, 0, VK_WHOLE_SIZE, 0, &data); },
                     VK_ERROR_MEMORY_MAP_FAILED,
                     "device profile: vkMapMemory: memory type 0 is not HOST_VISIBLE");
    vkFreeMemory(d.device, memory, nullptr);
}

TEST(Memory, AHeapHoldsNoMoreThanItsSize) {
    t::LayerDevice d;
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = 2 << 20;  // heap 1 has 1 MiB
    info.memoryTypeIndex = 2;
    VkDeviceMemory memory;
    t::expectRefused([&] { return vkAllocateMemory(d.device, &info, nullptr, &memory); },
                     VK_ERROR_OUT_OF_DEVICE_MEMORY, "device profile: vkAllocateMemory: heap 1");
}

TEST(Memory, NonCoherentWritesMustBeFlushedBeforeASubmission) {
    t::LayerDevice d;
    const VkDeviceMemory memory = d.allocate(1, 4096);
    void* data = nullptr;
    ASSERT_EQ(vkMapMemory(d.device, memory, 0, VK_WHOLE_SIZE, 0, &data), VK_SUCCESS);
    std::memset(data, 7, 100);
    t::expectRefused([&] { return d.submit(); }, VK_ERROR_VALIDATION_FAILED_EXT,
                     "device profile: vkQueueSubmit: memory type 1 is not HOST_COHERENT");

    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE, nullptr, memory, 64, 256};
    t::expectRefused([&] { return vkFlushMappedMemoryRanges(d.device, 1, &range); },
                     VK_ERROR_VALIDATION_FAILED_EXT,
                     "vkFlushMappedMemoryRanges: offset 64 is not a multiple of "
                     "nonCoherentAtomSize 256");
    range.offset = 0;
    range.size = 100;
    t::expectRefused([&] { return vkFlushMappedMemoryRanges(d.device, 1, &range); },
                     VK_ERROR_VALIDATION_FAILED_EXT,
                     "size 100 is not a multiple of nonCoherentAtomSize 256");
    range.size = 256;
    EXPECT_EQ(vkFlushMappedMemoryRanges(d.device, 1, &range), VK_SUCCESS);
    EXPECT_EQ(d.submit(), VK_SUCCESS);
    vkUnmapMemory(d.device, memory);
    vkFreeMemory(d.device, memory, nullptr);
}

}  // namespace
