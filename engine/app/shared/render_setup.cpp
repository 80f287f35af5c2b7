#include "app/shared/render_setup.hpp"

#include <string>

#include "cli/option_wording.hpp"
#include "core/log.hpp"

namespace crystals {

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

Renderer createRenderer(const Options& o, VkExtent2D extent, const vk::Device& device,
                        const AssetSource& assets, const Log& log,
                        std::optional<OverlayAtlas> overlay) {
    RendererConfig config = rendererConfig(o, extent, device, log);
    config.overlayAtlas = std::move(overlay);
    return wordedAsChainOptions([&] { return Renderer(device, assets, config); });
}

AssetSource openAssets(const Options& o) {
    return wordedAs("--assets: ", [&] { return AssetSource(o.assets); });
}

void checkSize(const Options& o, const vk::Device& device) {
    wordedAs<Error, UsageError>("--size ", [&] { checkExtent(device, {o.width, o.height}); });
}

}  // namespace crystals
