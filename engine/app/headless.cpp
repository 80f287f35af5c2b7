#include "app/headless.hpp"

#include <chrono>
#include <cstring>
#include <iostream>
#include <optional>

#include "app/benchmark_report.hpp"
#include "app/event_playback.hpp"
#include "app/frame_stats.hpp"
#include "app/interrupt.hpp"
#include "app/overlay.hpp"
#include "app/progress.hpp"
#include "app/pipeline_cache_file.hpp"
#include "app/render_setup.hpp"
#include "app/sequence_output.hpp"
#include "app/simulation.hpp"
#include "assets/asset_source.hpp"
#include "cli/option_wording.hpp"
#include "core/log.hpp"
#include "render/gl_conventions.hpp"
#include "render/readback.hpp"
#include "vk/device.hpp"
#include "vk/instance.hpp"

namespace crystals {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0, Clock::time_point t1) {
    return std::chrono::duration<double, std::milli>(t1 - t0).count();
}

// Window-only options given to a headless run: said once, not an error.
void warnWindowOnly(const Options& o, const Log& log) {
    if (o.windowOnly.empty()) return;
    std::string names;
    for (const std::string& n : o.windowOnly) names += (names.empty() ? "" : ", ") + n;
    log.warning(names + ": for the window; ignored off screen");
}

// Frame k's state at its time on the fixed clock, with the overlay drawn over it when shown
// (without a mouse: nothing is clicked).
FrameState frameStateAt(const Options& o, const SceneState& scene, uint32_t k,
                        const Renderer& renderer, Overlay* overlay) {
    FrameState state = makeFrameState(scene, fixedFrameTime(k), k, o.width, o.height, o.fovDegrees);
    if (overlay) {
        OverlayActions none;
        state.overlay =
            overlay->build(scene, state, o.fovDegrees, renderer, float(1000.0 / kFixedFrameRate),
                           {.displaySize = {float(o.width), float(o.height)}}, none);
    }
    return state;
}

}  // namespace

int listDevices(const Options& options, const Log& log, vk::ValidationReport& report) {
    vk::Instance instance = createInstanceFor(options, {}, log, report);
    std::cout << vk::describeGpus(vk::listGpus(instance));
    return 0;
}

int runHeadless(const Options& o, const Log& log, vk::ValidationReport& report) {
    const InterruptWatch interrupts;
    // An output that cannot be written (or a video without ffmpeg) fails before any rendering.
    std::optional<SequenceOutput> output;
    if (!o.benchmark) output.emplace(o, log);

    vk::Instance instance = createInstanceFor(o, {}, log, report);
    const auto gpus = vk::listGpus(instance);
    const vk::GpuInfo& gpu = chooseGpuFor(o, gpus);
    log.info(std::string("device: ") + gpu.properties.deviceName);
    warnWindowOnly(o, log);
    const PipelineCacheFile pipelineCache(o.pipelineCache, gpu.properties, log);
    vk::Device device(gpu, VK_NULL_HANDLE, log, pipelineCache.initialData());
    const PipelineCacheSave savedAtExit(pipelineCache, device);
    const VkExtent2D extent{o.width, o.height};
    checkSize(o, device);

    AssetSource assets = openAssets(o);
    std::optional<Overlay> overlay;  // --overlay
    if (o.overlay) overlay.emplace(o, gpu.properties.deviceName, false);
    Renderer renderer = createRenderer(o, extent, device, assets, log,
                                       overlay ? std::optional(overlay->atlas()) : std::nullopt);
    OffscreenFrames frames(device, extent);
    EventPlayback events(o.events);
    SceneState scene = startScene(o);
    // A range starting later: the keys of earlier frames pressed at their own times.
    events.pressBefore(o.firstFrame, scene, fixedFrameTime);
    if (overlay) overlay->recordEarlierFrames(o.firstFrame, float(1000.0 / kFixedFrameRate));
    // --benchmark: a warm-up frame (first_frame_ms), then --frames timed ones.
    const uint32_t count = o.benchmark ? o.frames + 1 : o.frames;
    Progress progress(count, o.progress);
    const auto start = Clock::now();
    // ms since start; the intervals only for --benchmark's exact percentiles.
    FrameTimes times(0.0, o.benchmark, o.benchmark ? o.frames : 0);
    const auto wanted = [&](uint32_t k) { return output && output->wants(k); };

    // Hands frame k to the output (or times it) once the GPU is done with it.
    auto finish = [&](uint32_t k) {
        auto pixels = frames.wait(k % kFramesInFlight);
        times.frameDone(msSince(start, Clock::now()));
        if (wanted(k)) output->take(k, pixels);
        progress.update(k + 1 - o.firstFrame, output ? output->pending() : 0);
    };

    // Frames first .. end - 1; a signal stops the loop after the frame in hand.
    const uint32_t first = o.firstFrame, end = o.firstFrame + count;
    uint32_t k = first;
    for (; k < end && interrupts.received() == 0; ++k) {
        const double t = fixedFrameTime(k);
        events.pressThrough(k, scene, t);
        const FrameState state = frameStateAt(o, scene, k, renderer, overlay ? &*overlay : nullptr);
        frames.submit(k % kFramesInFlight, renderer, state, wanted(k));
        if (k > first) finish(k - 1);
    }
    if (k > first) finish(k - 1);
    // Then the encoders' last waits, which a signal ends too (finish() returns false).
    const bool drawnAll = interrupts.received() == 0;
    bool finished = false;
    if (drawnAll) {
        progress.end(count, output ? &*output : nullptr);
        finished = !output || output->finish(o.frames);
    }
    if (const int signal = finished ? 0 : interrupts.received()) {
        progress.stop(k - first, output ? output->pending() : 0);  // unless end() closed it
        if (output) output->interrupt();
        log.warning(std::string(::strsignal(signal)) + ": stopped after " +
                    std::to_string(k - first) + " frame(s); only complete files are left");
        return 128 + signal;
    }
    if (o.benchmark)
        std::cout << benchmarkJson(times, o, {gpu.properties.deviceName, renderer.samples()})
                  << std::endl;
    return 0;
}

}  // namespace crystals
