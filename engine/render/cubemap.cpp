#include "render/cubemap.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <functional>
#include <future>

#include "assets/asset_source.hpp"
#include "core/error.hpp"
#include "io/image_decode.hpp"
#include "scene/scene.hpp"
#include "vk/check.hpp"
#include "vk/huge_pages.hpp"
#include "vk/sampler.hpp"

namespace crystals {
namespace {

constexpr VkFormat kFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkImageUsageFlags kUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
// The pixel budget of a face: 4096x4096 RGBA8 is 64 MiB, 85 MiB with its mip chain; two decode
// at a time.
constexpr uint32_t kMaxCubeFaceSide = 4096;

// Where each level of a face's mip chain lies in its staging buffer, level after level.
struct ChainLayout {
    uint32_t side = 0;
    std::vector<VkDeviceSize> offsets;
    VkDeviceSize bytes = 0;
};

ChainLayout chainLayout(uint32_t side) {
    ChainLayout layout{side, {}, 0};
    const uint32_t levels = std::bit_width(side);
    for (uint32_t l = 0, s = side; l < levels; ++l, s = std::max(1u, s / 2)) {
        layout.offsets.push_back(layout.bytes);
        layout.bytes += VkDeviceSize(s) * s * 4;
    }
    return layout;
}

// Level 1 onwards from level 0, in place: each a 2x2 box average of the one before (what a
// linear blit at exactly half size gives). Made on the CPU, in the decoding thread: llvmpipe's
// blits took longer than decoding all six faces.
void buildMips(uint8_t* texels, const ChainLayout& layout) {
    for (uint32_t l = 1, src = layout.side; l < layout.offsets.size();
         ++l, src = std::max(1u, src / 2)) {
        const uint32_t dst = std::max(1u, src / 2);
        const uint8_t* in = texels + layout.offsets[l - 1];
        uint8_t* out = texels + layout.offsets[l];
        for (uint32_t y = 0; y < dst; ++y) {
            const uint8_t* row0 = in + size_t(std::min(2 * y, src - 1)) * src * 4;
            const uint8_t* row1 = in + size_t(std::min(2 * y + 1, src - 1)) * src * 4;
            for (uint32_t x = 0; x < dst; ++x) {
                const size_t x0 = size_t(std::min(2 * x, src - 1)) * 4;
                const size_t x1 = size_t(std::min(2 * x + 1, src - 1)) * 4;
                for (size_t c = 0; c < 4; ++c)
                    out[(size_t(y) * dst + x) * 4 + c] = static_cast<uint8_t>(
                        (row0[x0 + c] + row0[x1 + c] + row1[x0 + c] + row1[x1 + c] + 2) / 4);
            }
        }
    }
}

// Face `face`'s copies from its staging buffer, every level.
std::vector<VkBufferImageCopy> faceCopies(const ChainLayout& layout, uint32_t face) {
    std::vector<VkBufferImageCopy> copies(layout.offsets.size());
    for (uint32_t l = 0; l < copies.size(); ++l) {
        const uint32_t s = std::max(1u, layout.side >> l);
        copies[l] = {};
        copies[l].bufferOffset = layout.offsets[l];
        copies[l].imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, face, 1};
        copies[l].imageExtent = {s, s, 1};
    }
    return copies;
}

// The six faces' headers, before any is decoded: square, of one size, within the device's cube
// limit and the pixel budget. Returns the side.
uint32_t checkFaceSizes(const vk::Device& device, const AssetSource& assets,
                        const std::function<std::string(size_t)>& label) {
    const uint32_t maxSide =
        std::min(kMaxCubeFaceSide, device.properties().limits.maxImageDimensionCube);
    uint32_t side = 0;
    for (size_t i = 0; i < 6; ++i) {
        const ImageSize size = readImageSize(assets.get(std::string(kSkyboxFaces[i])), label(i));
        const std::string dims = std::to_string(size.width) + "x" + std::to_string(size.height);
        if (size.width != size.height)
            throw Error(label(i) + ": skybox face of " + dims +
                        " is not square; expected six square faces of one size");
        if (size.width > maxSide)
            throw Error(label(i) + ": skybox face of " + dims + " is beyond the limit of " +
                        std::to_string(maxSide) + "x" + std::to_string(maxSide) +
                        (maxSide == kMaxCubeFaceSide ? " (the engine's pixel budget)"
                                                     : " (the device's maxImageDimensionCube)"));
        if (i == 0) side = size.width;
        if (size.width != side)
            throw Error(label(i) + ": skybox face of " + dims + " is not of the size of " +
                        std::string(kSkyboxFaces[0]) + " (" + std::to_string(side) + "x" +
                        std::to_string(side) + "); expected six square faces of one size");
    }
    return side;
}

// Whether the cube map can be a linear image that the host reads in place: on a CPU device, where
// the format allows a linear cube map of this size and chain.
bool readByHost(const vk::Device& device, uint32_t side, uint32_t levels) {
    if (!vk::memoryIsProcessMemory(device)) return false;
    VkImageFormatProperties props;
    if (vkGetPhysicalDeviceImageFormatProperties(
            device.physical(), kFormat, VK_IMAGE_TYPE_2D, VK_IMAGE_TILING_LINEAR, kUsage,
            VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT, &props) != VK_SUCCESS)
        return false;
    return side <= props.maxExtent.width && levels <= props.maxMipLevels &&
           props.maxArrayLayers >= 6;
}

std::vector<CubeLevel> hostLevels(const vk::Device& device, const vk::Image& image) {
    std::vector<CubeLevel> levels(image.desc.mipLevels);
    for (uint32_t l = 0; l < levels.size(); ++l) {
        levels[l].side = std::max(1u, image.desc.extent.width >> l);
        for (uint32_t face = 0; face < 6; ++face) {
            const vk::HostTexels texels = vk::hostTexels(device, image, l, face);
            if (face > 0 && size_t(texels.rowPitch) != levels[l].rowPitch)
                return {};  // the host sky takes one pitch a level
            levels[l].faces[face] = texels.data;
            levels[l].rowPitch = size_t(texels.rowPitch);
        }
    }
    return levels;
}

}  // namespace

Cubemap loadCubemap(const vk::Device& device, vk::CommandPool& pool, const AssetSource& assets) {
    // Decoding dominates start-up, memory too. Each face is decoded straight into one of two
    // staging buffers and gets its mip chain there, on a thread, while the face before it is
    // copied from the other: no decoded copy of a face is kept, and the only memory beyond the
    // cube map itself is the two buffers, reused (fresh pages cost as much as the decode).
    const auto label = [&](size_t i) {
        const std::string name(kSkyboxFaces[i]);
        return assets.origin(name) + ":" + name;
    };
    const ChainLayout layout = chainLayout(checkFaceSizes(device, assets, label));
    const auto levels = static_cast<uint32_t>(layout.offsets.size());
    // Read back by the mip chain's averages: host-cached where the device has it.
    std::array<vk::Buffer, 2> staging;
    for (vk::Buffer& b : staging)
        b = vk::createBuffer(device, layout.bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                             vk::HostAccess::Read);
    auto decodeFace = [&](size_t i) {
        auto bytes = assets.get(std::string(kSkyboxFaces[i]));
        auto* texels = static_cast<uint8_t*>(staging[i % 2].mapped);
        return std::async(std::launch::async, [bytes, texels, &layout, label = label(i)] {
            const size_t side = layout.side;
            decodeImageInto(bytes, label, {texels, side * side * 4});
            buildMips(texels, layout);
        });
    };
    // After the buffers: a decode still running when an error leaves is waited for first.
    std::array<std::future<void>, 6> pending;
    pending[0] = decodeFace(0);
    pending[1] = decodeFace(1);

    Cubemap out;
    const bool hostRead = readByHost(device, layout.side, levels);
    out.image = vk::createImage(device, {.format = kFormat,
                                         .extent = {layout.side, layout.side},
                                         .usage = kUsage,
                                         .mipLevels = levels,
                                         .cube = true,
                                         .hostRead = hostRead});
    // The host reads it in the GENERAL layout, the shaders sample it there too.
    const vk::ImageTransition toSampled =
        hostRead ? vk::ImageTransition{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                       VK_IMAGE_LAYOUT_GENERAL,
                                       VK_PIPELINE_STAGE_TRANSFER_BIT,
                                       VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
                                           VK_PIPELINE_STAGE_HOST_BIT,
                                       VK_ACCESS_TRANSFER_WRITE_BIT,
                                       VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_HOST_READ_BIT}
                 : vk::kTransferDstToShaderRead;
    VkImage image = out.image.image;
    for (uint32_t i = 0; i < 6; ++i) {
        pending[i].get();
        pool.submitAndWait([&](VkCommandBuffer cmd) {
            if (i == 0)
                vk::transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                                    vk::kUndefinedToTransferDst);
            const std::vector<VkBufferImageCopy> copies = faceCopies(layout, i);
            vkCmdCopyBufferToImage(cmd, staging[i % 2].buffer, image,
                                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, levels, copies.data());
            if (i == 5) vk::transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, toSampled);
        });
        if (i + 2 < 6) pending[i + 2] = decodeFace(i + 2);
    }

    if (hostRead) {
        out.layout = VK_IMAGE_LAYOUT_GENERAL;
        out.hostLevels = hostLevels(device, out.image);
    }
    out.sampler = vk::createClampedSampler(device, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR,
                                           static_cast<float>(levels));
    return out;
}

}  // namespace crystals
