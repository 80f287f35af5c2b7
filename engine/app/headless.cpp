#include "app/headless.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <numeric>

#include "app/simulation.hpp"
#include "app/vk_options.hpp"
#include "assets/asset_source.hpp"
#include "core/log.hpp"
#include "io/png.hpp"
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

void printBenchmark(std::vector<double> frameMs, double firstMs, double totalMs, const Options& o,
                    const std::string& device) {
    std::sort(frameMs.begin(), frameMs.end());
    auto pct = [&](double p) {
        if (frameMs.empty()) return 0.0;
        size_t i = static_cast<size_t>(p * double(frameMs.size() - 1) + 0.5);
        return frameMs[std::min(i, frameMs.size() - 1)];
    };
    double mean = frameMs.empty() ? 0.0
                                  : std::accumulate(frameMs.begin(), frameMs.end(), 0.0) /
                                        double(frameMs.size());
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "{\"frames\": %u, \"mean_ms\": %.3f, \"median_ms\": %.3f, \"p95_ms\": %.3f, "
                  "\"p99_ms\": %.3f, \"fps\": %.2f, \"first_frame_ms\": %.3f, \"width\": %u, "
                  "\"height\": %u, ",
                  o.frames, mean, pct(0.5), pct(0.95), pct(0.99),
                  totalMs > 0 ? 1000.0 * o.frames / totalMs : 0.0, firstMs, o.width, o.height);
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
    const bool pattern = isFramePattern(o.out);
    // An output that cannot be written fails before any rendering.
    if (!o.benchmark) checkWritable(framePath(o.out, 0));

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
    checkExtent(device, extent);

    AssetSource assets(o.assets);
    RendererConfig config{extent, chooseSampleCount(device, o.msaa, log), o.effects};
    config.chain = o.chain;
    config.shaderDir = o.shaderDir;
    config.log = &log;
    Renderer renderer(device, assets, config);
    OffscreenFrames frames(device, extent);

    std::map<uint32_t, std::vector<char>> events;
    for (const auto& e : o.events) events[e.frame].push_back(e.key);

    SceneState scene;
    if (o.camera) {
        scene.camera.position = o.camera->position;
        scene.camera.direction = o.camera->direction;
    }
    Progress progress(o.frames);
    std::vector<double> frameMs;
    const auto start = Clock::now();
    auto lastDone = start;
    double firstMs = 0.0;

    // Writes (or times) frame k once the GPU is done with it.
    auto finish = [&](uint32_t k) {
        auto pixels = frames.wait(k % kFramesInFlight);
        const auto now = Clock::now();
        if (k == 0)
            firstMs = msSince(start, now);
        else
            frameMs.push_back(msSince(lastDone, now));
        lastDone = now;
        const bool last = k + 1 == o.frames;
        if (!o.benchmark && (pattern || last)) {
            const std::string path = framePath(o.out, k);
            writePng(path, o.width, o.height, pixels, gl::kImagesBottomUp);
            if (!pattern) log.normal("wrote " + path);
        }
        progress.update(k + 1);
    };

    for (uint32_t k = 0; k < o.frames; ++k) {
        const double t = k / 60.0;  // headless frame k is at k/60 s
        for (char key : events[k]) pressKey(scene, key, t);
        const FrameState state = makeFrameState(scene, t, k, o.width, o.height, o.fovDegrees);
        const bool readback = !o.benchmark && (pattern || k + 1 == o.frames);
        frames.submit(k % kFramesInFlight, renderer, state, readback);
        if (k > 0) finish(k - 1);
    }
    finish(o.frames - 1);
    if (pattern) log.normal("wrote " + std::to_string(o.frames) + " frames as " + o.out);
    if (o.benchmark)
        printBenchmark(frameMs, firstMs, msSince(start, lastDone), o, gpu.properties.deviceName);
    return 0;
}

}  // namespace crystals
