#include "render/cubemap.hpp"

#include <bit>
#include <cstring>
#include <functional>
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
// The pixel budget of a face: 4096x4096 RGBA8 is 64 MiB, 85 MiB with its mip chain; two decode
// at a time.
constexpr uint32_t kMaxCubeFaceSide = 4096;

// One face and its whole mip chain, level after level, each a 2x2 box average of the one
// before (what a linear blit at exactly half size gives). Made on the CPU, in the decoding
// thread: llvmpipe's blits took longer than decoding all six faces.
struct FaceChain {
    uint32_t size = 0;
    std::vector<uint8_t> texels;        // RGBA8, all levels
    std::vector<VkDeviceSize> offsets;  // of each level in `texels`
};

FaceChain buildChain(DecodedImage face) {
    FaceChain chain;
    chain.size = face.width;
    if (face.width != face.height) return chain;  // reported by the caller
    const uint32_t levels = std::bit_width(face.width);
    size_t total = 0;
    for (uint32_t l = 0, s = face.width; l < levels; ++l, s = std::max(1u, s / 2)) {
        chain.offsets.push_back(total);
        total += size_t(s) * s * 4;
    }
    chain.texels.resize(total);
    std::memcpy(chain.texels.data(), face.rgba.data(), face.rgba.size());
    for (uint32_t l = 1, src = face.width; l < levels; ++l, src = std::max(1u, src / 2)) {
        const uint32_t dst = std::max(1u, src / 2);
        const uint8_t* in = chain.texels.data() + chain.offsets[l - 1];
        uint8_t* out = chain.texels.data() + chain.offsets[l];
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
    return chain;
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

}  // namespace

Cubemap loadCubemap(const vk::Device& device, vk::CommandPool& pool, const AssetSource& assets) {
    // Decoding dominates start-up, memory too: faces decode (and get their mip chains) two at
    // a time, each uploaded through one face-sized staging buffer while the next decodes.
    const auto label = [&](size_t i) {
        const std::string name(kSkyboxFaces[i]);
        return assets.origin(name) + ":" + name;
    };
    checkFaceSizes(device, assets, label);
    auto decodeFace = [&](size_t i) {
        auto bytes = assets.get(std::string(kSkyboxFaces[i]));
        return std::async(std::launch::async, [bytes, label = label(i)] {
            return buildChain(decodeImage(bytes, label));
        });
    };
    std::array<std::future<FaceChain>, 6> pending;
    pending[0] = decodeFace(0);
    pending[1] = decodeFace(1);

    Cubemap out;
    vk::Buffer staging;
    uint32_t size = 0, levels = 0;
    for (size_t i = 0; i < 6; ++i) {
        FaceChain face = pending[i].get();
        if (i + 2 < 6) pending[i + 2] = decodeFace(i + 2);
        if (i == 0) {
            size = face.size;
            levels = static_cast<uint32_t>(face.offsets.size());
        }
        if (face.size != size || face.offsets.size() != levels || levels == 0)
            throw Error(label(i) + ": skybox face is not square or not of the size of " +
                        std::string(kSkyboxFaces[0]) + " (" + std::to_string(size) + "x" +
                        std::to_string(size) + "); expected six square faces of one size");
        if (i == 0) {
            out.image = vk::createImage(
                device, {kFormat,
                         {size, size},
                         VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT,
                         VK_SAMPLE_COUNT_1_BIT,
                         levels,
                         true});
            staging = vk::createBuffer(device, face.texels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                       vk::HostAccess::Write);
        }
        std::memcpy(staging.mapped, face.texels.data(), face.texels.size());
        VkImage image = out.image.image;
        pool.submitAndWait([&](VkCommandBuffer cmd) {
            if (i == 0)
                vk::transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                                    vk::kUndefinedToTransferDst);
            std::vector<VkBufferImageCopy> copies(levels);
            for (uint32_t l = 0; l < levels; ++l) {
                const uint32_t s = std::max(1u, size >> l);
                copies[l] = {};
                copies[l].bufferOffset = face.offsets[l];
                copies[l].imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l,
                                              static_cast<uint32_t>(i), 1};
                copies[l].imageExtent = {s, s, 1};
            }
            vkCmdCopyBufferToImage(cmd, staging.buffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                   levels, copies.data());
            if (i == 5)
                vk::transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                                    vk::kTransferDstToShaderRead);
        });
    }

    out.sampler = vk::createClampedSampler(device, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR,
                                           static_cast<float>(levels));
    return out;
}

}  // namespace crystals
