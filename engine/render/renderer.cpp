#include "render/renderer.hpp"

#include "assets/asset_source.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "scene/scene.hpp"

namespace crystals {
namespace {

constexpr VkDeviceSize kUniformBytesPerFrame = 64 * 1024;

std::vector<MeshData> loadSceneMeshes(const AssetSource& assets) {
    std::vector<MeshData> meshes;
    auto load = [&](std::string_view entry) {
        std::string name(entry);
        meshes.push_back(parseObj(asText(assets.get(name)), assets.origin(name) + ":" + name));
    };
    for (const auto& crystal : kCrystals) load(crystal.mesh);
    load(kSkyboxMesh);  // kSkyboxMeshIndex
    return meshes;
}

}  // namespace

VkSampleCountFlagBits chooseSampleCount(const vk::Device& device, uint32_t requested,
                                        const Log& log) {
    const VkSampleCountFlags supported = device.framebufferSampleCounts();
    uint32_t chosen = 1;
    for (uint32_t n = 1; n <= requested && n <= 64; n *= 2)
        if (supported & n) chosen = n;
    if (chosen != requested) {
        std::string counts;
        for (uint32_t n = 1; n <= 64; n *= 2)
            if (supported & n) counts += (counts.empty() ? "" : ", ") + std::to_string(n);
        log.warning("--msaa " + std::to_string(requested) + " is not supported by " +
                    device.properties().deviceName + " (supported: " + counts + "); using " +
                    std::to_string(chosen));
    }
    return static_cast<VkSampleCountFlagBits>(chosen);
}

void checkExtent(const vk::Device& device, VkExtent2D extent) {
    const auto& limits = device.properties().limits;
    const uint32_t maxW = std::min(limits.maxImageDimension2D, limits.maxFramebufferWidth);
    const uint32_t maxH = std::min(limits.maxImageDimension2D, limits.maxFramebufferHeight);
    if (extent.width == 0 || extent.height == 0 || extent.width > maxW || extent.height > maxH)
        throw Error("--size " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                    ": " + device.properties().deviceName + " renders from 1x1 up to " +
                    std::to_string(maxW) + "x" + std::to_string(maxH));
}

Renderer::Renderer(const vk::Device& device, const AssetSource& assets,
                   const RendererConfig& config)
    : device_(&device),
      uploadPool_(device, VK_COMMAND_POOL_CREATE_TRANSIENT_BIT),
      ring_(device, kUniformBytesPerFrame, kFramesInFlight),
      descriptors_(device, 64),
      meshes_(device, uploadPool_, loadSceneMeshes(assets)),
      cubemap_(loadCubemap(device, uploadPool_, assets)),
      scenePass_(device, chooseDepthFormat(device), config.samples),
      sceneDraws_(device, assets, scenePass_.renderPass(), config.samples, cubemap_, descriptors_,
                  ring_),
      post_(device, assets, config.effects, descriptors_) {
    resize(config.extent);
}

void Renderer::resize(VkExtent2D extent) {
    checkExtent(*device_, extent);
    targets_ = createTargets(*device_, extent, scenePass_.samples(), chooseDepthFormat(*device_));
    scenePass_.bindTargets(targets_);
    post_.bindTargets(targets_, ring_);
}

const vk::Image& Renderer::record(VkCommandBuffer cmd, uint32_t slot, const FrameState& state) {
    ring_.beginFrame(slot);

    // Scene pass: crystals, then the skybox behind them.
    scenePass_.begin(cmd, targets_.extent);
    sceneDraws_.record(cmd, ring_, meshes_, state);
    vkCmdEndRenderPass(cmd);

    // Post-processing chain, one full-screen pass per effect.
    return post_.record(cmd, ring_, targets_, state);
}

}  // namespace crystals
