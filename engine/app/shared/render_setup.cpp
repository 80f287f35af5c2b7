#include "app/shared/render_setup.hpp"

#include <string>

#include "app/shared/resident_pages.hpp"
#include "cli/option_wording.hpp"
#include "core/log.hpp"

namespace crystals {
namespace {

// Window-only options given to a headless run: said once, not an error.
void warnWindowOnly(const Options& o, const Log& log) {
    if (o.windowOnly.empty()) return;
    std::string names;
    for (const std::string& n : o.windowOnly) names += (names.empty() ? "" : ", ") + n;
    log.warning(names + ": for the window; ignored off screen");
}

// The device of the run, named in the log, and off screen the window-only options it ignores.
vk::GpuInfo announceGpu(const Options& o, const vk::Instance& instance, bool headless,
                        const Log& log) {
    const vk::GpuInfo gpu = chooseGpuFor(o, vk::listGpus(instance));
    log.info(std::string("device: ") + gpu.properties.deviceName);
    if (headless) warnWindowOnly(o, log);
    return gpu;
}

}  // namespace

RunDevice::RunDevice(const Options& o, const vk::Instance& instance, VkSurfaceKHR surface,
                     const Log& log)
    : gpu_(announceGpu(o, instance, surface == VK_NULL_HANDLE, log)),
      pipelineCache_(o.pipelineCache, gpu_.properties, log),
      device_(gpu_, surface, log, pipelineCache_.initialData()),
      savedAtExit_(pipelineCache_, device_) {
    releaseStartUpPages(log, StartUpMoment::DeviceMade);
}

RendererConfig rendererConfig(const Options& o, VkExtent2D extent, const vk::Device& device,
                              const Log& log) {
    const VkSampleCountFlagBits samples = chooseSampleCount(device, o.msaa);
    if (samples != o.msaa)
        log.warning("--msaa " + std::to_string(o.msaa) + " is not supported by " +
                    device.properties().deviceName + " (supported: " +
                    supportedSampleCounts(device) + "); using " + std::to_string(int(samples)));
    RendererConfig config{extent, samples, o.effects};
    config.chain = o.chain;
    config.shaderDir = o.shaderDir;
    config.uniforms = o.uniforms;
    config.log = &log;
    return config;
}

SceneState startScene(const Options& o) {
    SceneState scene;
    if (o.camera) {
        scene.camera.position = o.camera->position;
        scene.camera.direction = o.camera->direction;
    }
    return scene;
}

Renderer& startRenderer(std::optional<Renderer>& renderer, const Options& o, VkExtent2D extent,
                        const vk::Device& device, const AssetSource& assets, const Log& log,
                        std::optional<OverlayAtlas> overlay) {
    RendererConfig config = rendererConfig(o, extent, device, log);
    config.overlayAtlas = std::move(overlay);
    return wordedAsChainOptions(
        [&]() -> Renderer& { return renderer.emplace(device, assets, config); });
}

AssetSource openAssets(const Options& o) {
    return wordedAs("--assets: ", [&] { return AssetSource(o.assets); });
}

void checkSize(const Options& o, const vk::Device& device) {
    wordedAs<Error, UsageError>("--size ", [&] { checkExtent(device, {o.width, o.height}); });
}

}  // namespace crystals
