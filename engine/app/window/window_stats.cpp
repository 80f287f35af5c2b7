#include "app/window/window_stats.hpp"

#include <cstdio>

namespace crystals {

std::string describeChain(const Renderer& renderer) {
    std::string effects;
    for (size_t i = 0; i < renderer.effectCount(); ++i)
        effects += (effects.empty() ? "" : ", ") + renderer.effectLabel(i) +
                   (renderer.effectEnabled(i) ? "" : " (off)");
    return effects.empty() ? "none" : effects;
}

void WindowTitle::refresh(double now, const Renderer& renderer) {
    const double elapsed = now - since_;
    char fps[64] = "";
    if (elapsed > 0 && frames_ > 0)
        std::snprintf(fps, sizeof fps, " - %.1f frames/s", frames_ / elapsed);
    window_->setTitle(kWindowTitle + std::string(fps) + " - effects: " + describeChain(renderer));
    frames_ = 0;
    since_ = now;
}

void WindowTitle::frameDrawn(double now, const Renderer& renderer) {
    constexpr double kRefreshSeconds = 0.5;
    ++frames_;
    if (now - since_ >= kRefreshSeconds) refresh(now, renderer);
}

std::string windowSummary(uint32_t frames, const FrameTimes& times, VkExtent2D extent,
                          const std::string& presentation) {
    if (times.intervals().empty()) return {};
    const FrameTimeStats stats = frameTimeStats(times.intervals());
    char line[256];
    std::snprintf(line, sizeof line,
                  "window: %u frames presented, %.2f frames/s after the first (median %.2f "
                  "ms, p95 %.2f ms), %ux%u, %s",
                  frames, times.intervals().size() / stats.total, 1000.0 * stats.median,
                  1000.0 * stats.p95, extent.width, extent.height, presentation.c_str());
    return line;
}

std::string overlayFrameLine(const FramePanel& shown) {
    char line[96];
    std::snprintf(line, sizeof line, "overlay: last shown %.1f frames/s, frame time %.2f ms",
                  shown.framesPerSecond, shown.frameMs);
    return line;
}

}  // namespace crystals
