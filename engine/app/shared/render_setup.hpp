// The set-up sequence both modes run, headless (app/headless/headless.cpp) and in the window
// (app/window/window_app.cpp), each adding only what differs (the window's surface and output
// stage, the headless --size check, the overlay's device line): the device (RunDevice: the GPU
// named in the log, its pipeline cache read, the device made with it, the start-up pages released),
// the assets (openAssets), the renderer (startRenderer), the scene at frame 0 (startScene).
#pragma once

#include <optional>

#include "app/shared/pipeline_cache_file.hpp"
#include "app/shared/simulation.hpp"
#include "assets/asset_source.hpp"
#include "cli/option_wording.hpp"
#include "cli/options.hpp"
#include "core/non_copyable.hpp"
#include "render/renderer.hpp"
#include "vk/device.hpp"
#include "vk/instance.hpp"
#include "vk/physical_device.hpp"

namespace crystals {

class Log;

// The device a run draws with, in this order: the GPU --gpu names (or the best one of
// `instance`) named in the log, the window-only options said to be ignored when there is no
// `surface` (a headless run), the GPU's pipeline cache read, the device made with it
// (presenting to `surface` unless it is null), the start-up pages released. The cache is
// written when it goes, unless an exception is on its way (PipelineCacheSave).
class RunDevice : NonMovable {
  public:
    RunDevice(const Options& o, const vk::Instance& instance, VkSurfaceKHR surface, const Log& log);

    const vk::GpuInfo& gpu() const { return gpu_; }
    const vk::Device& device() const { return device_; }
    operator const vk::Device&() const { return device_; }  // NOLINT

  private:
    vk::GpuInfo gpu_;
    PipelineCacheFile pipelineCache_;
    vk::Device device_;
    PipelineCacheSave savedAtExit_;
};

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

// The renderer of rendererConfig(), made in `renderer` (a Renderer is never moved: it points
// into itself), its unknown --effects names worded as that option. `overlay`: the overlay's
// font, when it is drawn.
Renderer& startRenderer(std::optional<Renderer>& renderer, const Options& o, VkExtent2D extent,
                        const vk::Device& device, const AssetSource& assets, const Log& log,
                        std::optional<OverlayAtlas> overlay = std::nullopt);
// The embedded assets, with the --assets archive over them (its faults worded as --assets).
AssetSource openAssets(const Options& o);
// Throws when `device` cannot render --size (worded as --size).
void checkSize(const Options& o, const vk::Device& device);

// The scene at frame 0: no animation running, the camera at --camera if given.
SceneState startScene(const Options& o);

}  // namespace crystals
