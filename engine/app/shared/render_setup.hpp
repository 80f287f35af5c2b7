// What a run starts from, headless or in the window: the renderer's configuration and the
// scene, both from the options.
#pragma once

#include "app/shared/simulation.hpp"
#include "assets/asset_source.hpp"
#include "cli/option_wording.hpp"
#include "cli/options.hpp"
#include "render/renderer.hpp"

namespace crystals {

class Log;

// The renderer for `extent`: the options' sample count (lowered to what `device` supports,
// with a warning), post chain and shader folder, logging to `log`.
RendererConfig rendererConfig(const Options& o, VkExtent2D extent, const vk::Device& device,
                              const Log& log);

// Runs `f`, which makes a Renderer: its unknown --effects names are worded as that option, and
// its --uniform settings that fit no effect, as usage errors (exit status 2).
template <class F>
decltype(auto) wordedAsChainOptions(F&& f) {
    try {
        return wordedAs<UnknownEffect, UsageError>("--effects: ", f);
    } catch (const UniformSettingError& e) {
        throw UsageError(std::string("--uniform ") + e.what());
    }
}

// The renderer of rendererConfig(), its unknown --effects names worded as that option.
// `overlay`: the overlay's font, when it is drawn.
Renderer createRenderer(const Options& o, VkExtent2D extent, const vk::Device& device,
                        const AssetSource& assets, const Log& log,
                        std::optional<OverlayAtlas> overlay = std::nullopt);
// The embedded assets, with the --assets archive over them (its faults worded as --assets).
AssetSource openAssets(const Options& o);
// Throws when `device` cannot render --size (worded as --size).
void checkSize(const Options& o, const vk::Device& device);

// The scene at frame 0: no animation running, the camera at --camera if given.
SceneState startScene(const Options& o);

}  // namespace crystals
