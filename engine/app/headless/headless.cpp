#include "app/headless/headless.hpp"

#include <chrono>
#include <cstring>
#include <iostream>
#include <optional>

#include "app/headless/existing_frames.hpp"
#include "app/headless/progress.hpp"
#include "app/headless/sequence_output.hpp"
#include "app/input/input.hpp"
#include "app/overlay/overlay.hpp"
#include "app/shared/benchmark_report.hpp"
#include "app/shared/event_playback.hpp"
#include "app/shared/frame_stats.hpp"
#include "app/shared/interrupt.hpp"
#include "app/shared/provenance.hpp"
#include "app/shared/render_setup.hpp"
#include "app/shared/resident_pages.hpp"
#include "app/shared/simulation.hpp"
#include "assets/asset_source.hpp"
#include "cli/option_wording.hpp"
#include "core/elapsed.hpp"
#include "core/log.hpp"
#include "render/gl_conventions.hpp"
#include "render/offscreen_frames.hpp"
#include "vk/device.hpp"
#include "vk/instance.hpp"

namespace crystals {
namespace {

using Clock = std::chrono::steady_clock;

// The overlay's frame time on the fixed clock.
constexpr float kFrameMs = float(1000.0 / kFixedFrameRate);

// --turn DX:DY: one frame's turn, as the window turns the camera for a drag of DX:DY pixels
// in a window of --size (app/input/input.cpp).
void turnOnce(const Options& o, Camera& camera) {
    if (!o.turn) return;
    turnCamera(camera, -float(o.turn->x) / float(o.width) * kDragTurnRadians,
               -float(o.turn->y) / float(o.height) * kDragTurnRadians);
}

// A frame submitted, not yet handed on: its number and its slot.
struct InFlight {
    uint32_t frame, slot;
};

// Frame k's state at its time on the fixed clock, with the overlay drawn over it when shown
// (without a mouse: nothing is clicked).
FrameState frameStateAt(const Options& o, const SceneState& scene, uint32_t k,
                        const Renderer& renderer, Overlay* overlay) {
    FrameState state = makeFrameState(scene, fixedFrameTime(k), k, o.width, o.height, o.fovDegrees);
    if (overlay) {
        OverlayActions none;
        state.overlay = overlay->build(scene, state, o.fovDegrees, renderer, kFrameMs,
                                       {.displaySize = {float(o.width), float(o.height)}}, none);
    }
    return state;
}

// All frames drawn: the encoders' count down to none, the output's last waits, then the
// closing progress line and the output's report; false when a signal ended those waits. An
// output's error goes through (the progress closes "failed").
bool drain(Progress& progress, uint32_t count, SequenceOutput* output, uint32_t drawn) {
    if (output) {
        progress.countDown(count, *output);
        if (!output->complete()) return false;
    }
    progress.end(count);
    if (output) output->report(drawn);
    return true;
}

// How far into its range a run was stopped: frames submitted, and those handed on or kept.
struct StopPoint {
    uint32_t frames, passed;
};

// After a signal that stopped the run: the closing progress line (unless drain() wrote it), the
// PNGs taken are written, a video is discarded; the exit status.
int stopped(int signal, StopPoint at, Progress& progress, SequenceOutput* output, const Log& log) {
    progress.stop(at.passed, output ? output->pending() : 0);
    if (output) output->interrupt();
    log.warning(std::string(::strsignal(signal)) + ": stopped after " + std::to_string(at.frames) +
                " frame(s); only complete files are left");
    return 128 + signal;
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
    const ExistingFrames existing(o, log);  // --skip-existing: the frames not drawn again

    vk::Instance instance = createInstanceFor(o, {}, log, report);
    const RunDevice run(o, instance, VK_NULL_HANDLE, log);
    const vk::GpuInfo& gpu = run.gpu();
    const vk::Device& device = run;
    const VkExtent2D extent{o.width, o.height};
    checkSize(o, device);

    AssetSource assets = openAssets(o);
    std::optional<Overlay> overlay;  // --overlay
    // Not the device's name: a headless frame is to be the same picture on every driver
    // (goldens, --self-check), and the name carries the driver's version ("LLVM 15.0.6"). The
    // PNG's crystals.device text names it.
    if (o.overlay) overlay.emplace(o, "device: named in the PNG's text", false);
    std::optional<Renderer> made;
    Renderer& renderer = startRenderer(made, o, extent, device, assets, log,
                                       overlay ? std::optional(overlay->atlas()) : std::nullopt);
    if (output) output->setProvenance(provenanceFields(o, gpu, renderer.samples()));
    OffscreenFrames frames(device, extent);
    EventPlayback events(o.events);
    SceneState scene = startScene(o);
    // A range starting later: the keys of earlier frames pressed at their own times.
    const uint32_t first = o.firstFrameNumber();
    events.pressBefore(first, scene, fixedFrameTime);
    for (uint32_t k = 0; k < first && o.turn; ++k) turnOnce(o, scene.camera);
    if (overlay) overlay->recordEarlierFrames(first, kFrameMs);
    // --benchmark: a warm-up frame (first_frame_ms), then --frames timed ones, which alone
    // the progress counts (as the range's frames, kept ones included).
    const uint32_t warmUp = o.benchmark ? 1 : 0, count = o.frameCount() + warmUp;
    const uint32_t end = first + count;
    Progress progress(o.frameCount(), o.progress);
    const auto start = Clock::now();
    // ms since start; the intervals only for --benchmark's exact percentiles.
    FrameTimes times(0.0, o.benchmark, o.benchmark ? o.frameCount() : 0);
    const auto wanted = [&](uint32_t k) { return output && output->wants(k); };

    // Hands a frame to the output (or times it) once the GPU is done with it. A kept frame
    // takes no slot of the ring.
    uint32_t drawn = 0, passed = 0;
    const auto pending = [&] { return output ? output->pending() : 0; };
    auto finish = [&](InFlight f) {
        auto pixels = frames.wait(f.slot);
        times.frameDone(msSince(start, Clock::now()));
        if (wanted(f.frame)) output->take(f.frame, pixels);
        if (++drawn > warmUp) progress.update(++passed, pending());
        if (drawn == 1 && f.frame + 1 < end)
            releaseStartUpPages(log, StartUpMoment::FirstFrameDone);
    };

    // Frames first .. end - 1; a signal stops the loop after the frame in hand. A frame kept
    // still advances the scene (its events) and the overlay's history, as if it were drawn.
    std::optional<InFlight> previous;
    uint32_t k = first;
    for (; k < end && interrupts.received() == 0; ++k) {
        events.pressThrough(k, scene, fixedFrameTime(k));
        if (k > first) turnOnce(o, scene.camera);  // frame k: turned k times
        if (existing.kept(k)) {
            if (overlay) overlay->recordEarlierFrames(1, kFrameMs);
            progress.frameKept(++passed, pending());
            continue;
        }
        const FrameState state = frameStateAt(o, scene, k, renderer, overlay ? &*overlay : nullptr);
        const InFlight now{k, frames.submit(renderer, state, wanted(k))};
        if (previous) finish(*previous);
        previous = now;
    }
    if (previous) finish(*previous);
    // Then the encoders' last waits, which a signal ends too (complete() returns false).
    const bool finished = interrupts.received() == 0 &&
                          drain(progress, o.frameCount(), output ? &*output : nullptr, drawn);
    if (const int signal = finished ? 0 : interrupts.received())
        return stopped(signal, {k - first, passed}, progress, output ? &*output : nullptr, log);
    if (o.benchmark)
        std::cout << benchmarkJson(times, o, {gpu.properties.deviceName, renderer.samples()})
                  << std::endl;
    return 0;
}

}  // namespace crystals
