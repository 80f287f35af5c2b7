// The frames in flight (engine/render/frame_ring) on lavapipe under the Khronos validation
// layer: slots taken in turn, a slot begun again only once its previous frame is done, a
// frame's semaphores passed to its submission, and the ring gone only after its frames (no
// validation message throughout: a pool reset or destroyed while in use would be one).
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "render/frame_ring.hpp"
#include "support/lavapipe_device.hpp"
#include "vk/memory.hpp"

namespace {

using namespace crystals;

class FrameRingTest : public test::LavapipeTest {
  protected:
    // A host-readable word per frame the GPU writes, so a test sees which frames have run.
    vk::Buffer word() {
        return vk::createBuffer(device_, 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Read);
    }
    static uint32_t read(const vk::Buffer& b) { return *static_cast<const uint32_t*>(b.mapped); }
    // Records the GPU's write of `value` into `target`, made visible to the host.
    static void recordWrite(const Frame& frame, const vk::Buffer& target, uint32_t value) {
        vkCmdFillBuffer(frame.cmd, target.buffer, 0, 4, value);
        VkBufferMemoryBarrier toHost{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
        toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
        toHost.srcQueueFamilyIndex = toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        toHost.buffer = target.buffer;
        toHost.size = VK_WHOLE_SIZE;
        vkCmdPipelineBarrier(frame.cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                             0, 0, nullptr, 1, &toHost, 0, nullptr);
    }
};

TEST_F(FrameRingTest, SlotsAreTakenInTurnAndOnlyASubmissionAdvances) {
    FrameRing ring(device_);
    std::vector<uint32_t> taken;
    for (int i = 0; i < 5; ++i) {
        const uint32_t next = ring.nextSlot();
        const Frame frame = ring.begin();
        EXPECT_EQ(frame.slot, next);
        EXPECT_EQ(ring.nextSlot(), next) << "begun, not yet submitted";
        EXPECT_EQ(ring.submit(), frame.slot);
        taken.push_back(frame.slot);
    }
    static_assert(kFramesInFlight == 2, "the slots below are for two frames in flight");
    EXPECT_EQ(taken, (std::vector<uint32_t>{0, 1, 0, 1, 0}));
}

TEST_F(FrameRingTest, ASlotIsBegunAgainOnlyWhenItsLastFrameIsDone) {
    FrameRing ring(device_);
    std::vector<vk::Buffer> words;
    for (uint32_t i = 0; i < 3 * kFramesInFlight; ++i) words.push_back(word());
    for (uint32_t i = 0; i < words.size(); ++i) {
        const Frame frame = ring.begin();
        // The frame that last used this slot has run to its end.
        if (i >= kFramesInFlight) {
            EXPECT_EQ(read(words[i - kFramesInFlight]), i - kFramesInFlight + 1);
        }
        recordWrite(frame, words[i], i + 1);
        ring.submit();
    }
    for (uint32_t slot = 0; slot < kFramesInFlight; ++slot) ring.wait(slot);
    for (uint32_t i = 0; i < words.size(); ++i) EXPECT_EQ(read(words[i]), i + 1);
}

TEST_F(FrameRingTest, WaitingForASlotWaitsForItsFrameOnly) {
    FrameRing ring(device_);
    const vk::Buffer first = word();
    recordWrite(ring.begin(), first, 7);
    const uint32_t slot = ring.submit();
    ring.wait(slot);
    EXPECT_EQ(read(first), 7u);
    ring.wait(ring.nextSlot());  // never submitted: its fence starts signalled
}

TEST_F(FrameRingTest, AFramesSemaphoresChainItToTheNext) {
    FrameRing ring(device_);
    const vk::UniqueSemaphore between = vk::createSemaphore(device_);
    const vk::Buffer first = word(), second = word();
    recordWrite(ring.begin(), first, 1);
    ring.submit({.signal = between});
    recordWrite(ring.begin(), second, 2);
    const uint32_t last = ring.submit({between, VK_PIPELINE_STAGE_TRANSFER_BIT});
    ring.wait(last);
    EXPECT_EQ(read(first), 1u);
    EXPECT_EQ(read(second), 2u);
}

TEST_F(FrameRingTest, TheRingGoesOnlyAfterItsFrames) {
    // A word per frame: frames in flight together never write the same memory.
    std::vector<vk::Buffer> written;
    for (uint32_t i = 0; i < kFramesInFlight; ++i) written.push_back(word());
    {
        FrameRing ring(device_);
        for (uint32_t i = 0; i < kFramesInFlight; ++i) {
            recordWrite(ring.begin(), written[i], 40 + i);
            ring.submit();
        }
    }  // its pools and fences destroyed: validation reports one still in use
    for (uint32_t i = 0; i < kFramesInFlight; ++i) EXPECT_EQ(read(written[i]), 40 + i);
}

}  // namespace
