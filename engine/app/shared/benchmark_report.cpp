#include "app/shared/benchmark_report.hpp"

#include <cstdio>

#ifndef CRYSTALS_VERSION
#define CRYSTALS_VERSION "unknown"
#endif

namespace crystals {
namespace {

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

}  // namespace

std::string benchmarkJson(const FrameTimes& times, const Options& o, const BenchmarkSetup& setup) {
    const FrameTimeStats stats = frameTimeStats(times.intervals());
    const size_t frames = times.intervals().size();
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "{\"frames\": %zu, \"mean_ms\": %.3f, \"median_ms\": %.3f, \"p95_ms\": %.3f, "
                  "\"p99_ms\": %.3f, \"fps\": %.2f, \"first_frame_ms\": %.3f, \"width\": %u, "
                  "\"height\": %u, \"msaa\": %u, \"msaa_requested\": %u, \"overlay\": %s, ",
                  frames, stats.mean, stats.median, stats.p95, stats.p99,
                  stats.total > 0 ? 1000.0 * double(frames) / stats.total : 0.0, times.first(),
                  o.width, o.height, setup.samples, o.msaa, o.overlay ? "true" : "false");
    // Off screen: no presentation; the window's paths are measured by scripts/bench window.
    // --turn: the camera turned every frame (the sky drawn anew), else null.
    const std::string turn =
        o.turn ? jsonString(std::to_string(o.turn->x) + ":" + std::to_string(o.turn->y)) : "null";
    return buf + ("\"effects\": " + jsonString(effectsText(o.effects))) + ", \"turn\": " + turn +
           ", \"present\": null, \"device\": " + jsonString(setup.device) +
           ", \"version\": " + jsonString(CRYSTALS_VERSION) + "}";
}

}  // namespace crystals
