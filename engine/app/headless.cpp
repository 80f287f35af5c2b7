#include "app/headless.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/event_playback.hpp"
#include "app/frame_output.hpp"
#include "app/frame_stats.hpp"
#include "app/option_wording.hpp"
#include "app/overlay.hpp"
#include "app/render_setup.hpp"
#include "app/simulation.hpp"
#include "assets/asset_source.hpp"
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

std::string effectsText(const std::vector<std::string>& effects) {
    std::string s;
    for (const auto& e : effects) s += (s.empty() ? "" : ",") + e;
    return s.empty() ? "none" : s;
}

std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) < 0x20) continue;
        out += c;
    }
    return out + "\"";
}

void printBenchmark(const FrameTimes& times, const Options& o, const std::string& device) {
    const FrameTimeStats stats = frameTimeStats(times.intervals());
    const double totalMs = times.last();
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "{\"frames\": %u, \"mean_ms\": %.3f, \"median_ms\": %.3f, \"p95_ms\": %.3f, "
                  "\"p99_ms\": %.3f, \"fps\": %.2f, \"first_frame_ms\": %.3f, \"width\": %u, "
                  "\"height\": %u, ",
                  o.frames, stats.mean, stats.median, stats.p95, stats.p99,
                  totalMs > 0 ? 1000.0 * o.frames / totalMs : 0.0, times.first(), o.width,
                  o.height);
    std::cout << buf << "\"effects\": " << jsonString(effectsText(o.effects))
              << ", \"device\": " << jsonString(device) << "}" << std::endl;
}

class Progress {
  public:
    explicit Progress(uint32_t total)
        : total_(total), enabled_(isatty(STDERR_FILENO)), start_(Clock::now()) {}
    void update(uint32_t done) {
        if (!enabled_) return;
        double s = msSince(start_, Clock::now()) / 1000.0;
        double fps = s > 0 ? done / s : 0.0;
        double left = fps > 0 ? (total_ - done) / fps : 0.0;
        std::fprintf(stderr, "\rframe %u/%u  %.1f frames/s  %.1f s left   ", done, total_, fps,
                     left);
        if (done == total_) std::fputc('\n', stderr);
    }

  private:
    uint32_t total_;
    bool enabled_;
    Clock::time_point start_;
};

}  // namespace

int listDevices(const Options& options, const Log& log, vk::ValidationReport& report) {
    vk::Instance instance = createInstanceFor(options, {}, log, report);
    std::cout << vk::describeGpus(vk::listGpus(instance));
    return 0;
}

int runHeadless(const Options& o, const Log& log, vk::ValidationReport& report) {
    const FrameOutput output(o.out, o.frames, log);
    // An output that cannot be written fails before any rendering.
    if (!o.benchmark) output.checkWritable();

    vk::Instance instance = createInstanceFor(o, {}, log, report);
    const auto gpus = vk::listGpus(instance);
    const vk::GpuInfo& gpu = chooseGpuFor(o, gpus);
    log.info(std::string("device: ") + gpu.properties.deviceName);
    if (!o.windowOnly.empty()) {
        std::string names;
        for (const std::string& n : o.windowOnly) names += (names.empty() ? "" : ", ") + n;
        log.warning(names + ": for the window; ignored off screen");
    }
    vk::Device device(gpu, VK_NULL_HANDLE, log);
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
    Progress progress(o.frames);
    const auto start = Clock::now();
    // ms since start; the intervals only for --benchmark's exact percentiles.
    FrameTimes times(0.0, o.benchmark, o.benchmark ? o.frames : 0);

    // Writes (or times) frame k once the GPU is done with it.
    auto finish = [&](uint32_t k) {
        auto pixels = frames.wait(k % kFramesInFlight);
        times.frameDone(msSince(start, Clock::now()));
        if (!o.benchmark && output.wants(k))
            output.write(k, o.width, o.height, pixels, gl::kImagesBottomUp);
        progress.update(k + 1);
    };

    for (uint32_t k = 0; k < o.frames; ++k) {
        const double t = fixedFrameTime(k);
        events.pressThrough(k, scene, t);
        FrameState state = makeFrameState(scene, t, k, o.width, o.height, o.fovDegrees);
        if (overlay) {  // on the fixed clock, without a mouse: nothing is clicked
            OverlayActions none;
            state.overlay = overlay->build(
                scene, state, o.fovDegrees, renderer, float(1000.0 / kFixedFrameRate),
                {.displaySize = {float(o.width), float(o.height)}}, none);
        }
        frames.submit(k % kFramesInFlight, renderer, state, !o.benchmark && output.wants(k));
        if (k > 0) finish(k - 1);
    }
    finish(o.frames - 1);
    output.finish(o.frames);
    if (o.benchmark) printBenchmark(times, o, gpu.properties.deviceName);
    return 0;
}

}  // namespace crystals
