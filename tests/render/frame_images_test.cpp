// The frame images on lavapipe under the Khronos validation layer (engine/render/targets,
// engine/vk/memory): on a CPU device each frame slot renders into colour images of its own that
// the host reads in place, rows without padding; a host-read image's mapped bytes are what the
// device wrote there, row by row.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "render/targets.hpp"
#include "support/lavapipe_device.hpp"
#include "vk/commands.hpp"

namespace {

using namespace crystals;

using FrameImagesTest = test::LavapipeTest;

TEST_F(FrameImagesTest, EachSlotHasItsOwnColourImagesReadInPlace) {
    ASSERT_EQ(device_.properties().deviceType, VK_PHYSICAL_DEVICE_TYPE_CPU);
    for (const VkExtent2D extent : {VkExtent2D{1280, 720}, VkExtent2D{320, 180}}) {
        for (const VkSampleCountFlagBits samples : {VK_SAMPLE_COUNT_1_BIT, VK_SAMPLE_COUNT_4_BIT}) {
            const RenderTargets t =
                createTargets(device_, extent, samples, chooseDepthFormat(device_));
            std::set<VkImage> images;
            std::set<const uint8_t*> pixels;
            for (const FrameColors& colors : t.frames) {
                for (const vk::Image* image : {&colors.scene, &colors.post[0], &colors.post[1]}) {
                    const std::string what = std::to_string(extent.width) + "x" +
                                             std::to_string(extent.height) + ", " +
                                             std::to_string(samples) + " samples";
                    ASSERT_NE(image->mapped, nullptr) << what;
                    EXPECT_EQ(image->rowPitch, VkDeviceSize(extent.width) * 4) << what;
                    images.insert(image->image);
                    pixels.insert(image->mapped);
                }
            }
            EXPECT_EQ(images.size(), 3 * kFramesInFlight) << "no two slots share an image";
            EXPECT_EQ(pixels.size(), 3 * kFramesInFlight) << "nor its memory";
        }
    }
}

// Each pixel's own value, copied into the image by the device, read back through the mapping at
// its row pitch (a width whose rows a driver might pad, and one it would not).
TEST_F(FrameImagesTest, AHostReadImageHoldsWhatTheDeviceWroteRowByRow) {
    vk::CommandPool pool(device_, VK_COMMAND_POOL_CREATE_TRANSIENT_BIT);
    for (const VkExtent2D extent : {VkExtent2D{301, 170}, VkExtent2D{256, 64}}) {
        const vk::Image image = vk::createImage(
            device_,
            {.format = kColorFormat,
             .extent = extent,
             .usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
             .hostRead = true});
        ASSERT_NE(image.mapped, nullptr);
        ASSERT_GE(image.rowPitch, VkDeviceSize(extent.width) * 4);
        std::vector<uint32_t> expected(size_t(extent.width) * extent.height);
        for (size_t i = 0; i < expected.size(); ++i) expected[i] = uint32_t(i * 2654435761u);
        vk::Buffer source = vk::createBuffer(
            device_, expected.size() * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::HostAccess::Write);
        std::memcpy(source.mapped, expected.data(), expected.size() * 4);
        pool.submitAndWait([&](VkCommandBuffer cmd) {
            vk::transitionImage(cmd, image.image, VK_IMAGE_ASPECT_COLOR_BIT,
                                vk::kUndefinedToTransferDst);
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {extent.width, extent.height, 1};
            vkCmdCopyBufferToImage(cmd, source.buffer, image.image,
                                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
            vk::transitionImage(cmd, image.image, VK_IMAGE_ASPECT_COLOR_BIT,
                                {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
                                 VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                                 VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_HOST_READ_BIT});
        });
        size_t wrong = 0;
        for (uint32_t y = 0; y < extent.height; ++y) {
            const uint8_t* row = image.mapped + y * image.rowPitch;
            for (uint32_t x = 0; x < extent.width; ++x) {
                uint32_t texel;
                std::memcpy(&texel, row + x * 4, 4);
                wrong += texel != expected[size_t(y) * extent.width + x];
            }
        }
        EXPECT_EQ(wrong, 0u) << extent.width << "x" << extent.height << ", row pitch "
                             << image.rowPitch;
    }
}

}  // namespace
