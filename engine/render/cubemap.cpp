#include "render/cubemap.hpp"

#include <bit>
#include <cstring>
#include <future>

#include "assets/asset_source.hpp"
#include "core/error.hpp"
#include "io/image_decode.hpp"
#include "scene/scene.hpp"
#include "vk/check.hpp"
#include "vk/sampler.hpp"

namespace crystals {
namespace {

constexpr VkFormat kFormat = VK_FORMAT_R8G8B8A8_UNORM;

void generateMips(VkCommandBuffer cmd, VkImage image, uint32_t size, uint32_t levels) {
    for (uint32_t level = 1; level < levels; ++level) {
        vk::transitionImage(
            cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
            {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
             VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
             VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT},
            level - 1, 1);
        const int32_t src = static_cast<int32_t>(std::max(1u, size >> (level - 1)));
        const int32_t dst = static_cast<int32_t>(std::max(1u, size >> level));
        VkImageBlit blit{};
        blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, 6};
        blit.srcOffsets[1] = {src, src, 1};
        blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 6};
        blit.dstOffsets[1] = {dst, dst, 1};
        vkCmdBlitImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image,
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
    }
    // Every level but the last is now TRANSFER_SRC; the last is TRANSFER_DST.
    if (levels > 1)
        vk::transitionImage(
            cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
            {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
             VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
             VK_ACCESS_TRANSFER_READ_BIT, VK_ACCESS_SHADER_READ_BIT},
            0, levels - 1);
    vk::transitionImage(
        cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
        {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
         VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
         VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT},
        levels - 1, 1);
}

}  // namespace

Cubemap loadCubemap(const vk::Device& device, vk::CommandPool& pool, const AssetSource& assets) {
    // Decoding dominates start-up, memory too: faces decode two at a time, each uploaded
    // through one face-sized staging buffer while the next decodes.
    auto decodeFace = [&](size_t i) {
        std::string name(kSkyboxFaces[i]);
        auto bytes = assets.get(name);
        std::string label = assets.origin(name) + ":" + name;
        return std::async(std::launch::async, [bytes, label] { return decodeImage(bytes, label); });
    };
    std::array<std::future<DecodedImage>, 6> pending;
    pending[0] = decodeFace(0);
    pending[1] = decodeFace(1);

    Cubemap out;
    vk::Buffer staging;
    uint32_t size = 0, levels = 0;
    for (size_t i = 0; i < 6; ++i) {
        DecodedImage face = pending[i].get();
        if (i + 2 < 6) pending[i + 2] = decodeFace(i + 2);
        if (i == 0) {
            size = face.width;
            levels = std::bit_width(size);
            out.image = vk::createImage(
                device, {kFormat,
                         {size, size},
                         VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                             VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT,
                         VK_SAMPLE_COUNT_1_BIT,
                         levels,
                         true});
            staging = vk::createBuffer(device, face.rgba.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                       vk::HostAccess::Write);
        }
        if (face.width != size || face.height != size)
            throw Error(assets.origin(std::string(kSkyboxFaces[i])) + ":" +
                        std::string(kSkyboxFaces[i]) + ": skybox face is " +
                        std::to_string(face.width) + "x" + std::to_string(face.height) +
                        "; expected square faces of one size (" + std::to_string(size) + "x" +
                        std::to_string(size) + " as " + std::string(kSkyboxFaces[0]) + ")");
        std::memcpy(staging.mapped, face.rgba.data(), face.rgba.size());
        VkImage image = out.image.image;
        pool.submitAndWait([&](VkCommandBuffer cmd) {
            if (i == 0)
                vk::transitionImage(
                    cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                    {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0,
                     VK_ACCESS_TRANSFER_WRITE_BIT});
            VkBufferImageCopy copy{};
            copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, static_cast<uint32_t>(i), 1};
            copy.imageExtent = {size, size, 1};
            vkCmdCopyBufferToImage(cmd, staging.buffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                   1, &copy);
            if (i == 5) generateMips(cmd, image, size, levels);
        });
    }

    out.sampler = vk::createClampedSampler(device, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR,
                                           static_cast<float>(levels));
    return out;
}

}  // namespace crystals
