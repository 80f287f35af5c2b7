#include "app/overlay/overlay.hpp"

#include "render/programs/builtin_effects.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace crystals {

Overlay::Overlay(const Options& o, std::string device, bool window) : shown_(o.overlay) {
    data_.frame.device = std::move(device);
    data_.frame.fixedClock = !window || !o.script.empty();
    data_.vsync = o.vsync;
    if (!window) data_.vsyncLocked = "headless: vsync is the window's (--vsync)";
    data_.scrollBars = window;
    for (const char* name : builtinEffectNames()) data_.builtins.emplace_back(name);
}

void Overlay::recordEarlierFrames(uint32_t count, float frameMs) {
    for (uint32_t i = 0; i < std::min<uint32_t>(count, kFrameHistory); ++i) history_.add(frameMs);
}

const OverlayFrame* Overlay::build(const SceneState& scene, const FrameState& frame,
                                   float fovDegrees, const Renderer& renderer, float frameMs,
                                   const OverlayInput& input, OverlayActions& actions) {
    history_.add(frameMs);
    if (!shown_) return nullptr;
    describeScene(data_, scene, frame, fovDegrees);
    history_.describe(data_.frame);
    data_.effects.resize(renderer.effectCount());
    for (size_t i = 0; i < data_.effects.size(); ++i)
        data_.effects[i] = {renderer.effectLabel(i), renderer.effectEnabled(i),
                            uniformSliders(renderer.effectUniforms(i))};
    data_.samples = renderer.samples();
    data_.sampleCounts = renderer.sampleChoices();
    return panel_.build(data_, input, actions);
}

std::optional<std::string> Overlay::layoutChange() {
    if (!shown_) return std::nullopt;
    const std::pair<float, glm::vec2> now{panel_.scale(), panel_.displaySize()};
    if (reported_ == now) return std::nullopt;
    reported_ = now;
    char head[64];
    std::snprintf(head, sizeof head, "overlay: scale %.2f in %.0fx%.0f:", now.first, now.second.x,
                  now.second.y);
    std::string line = head;
    for (const auto& w : panel_.windows()) {
        char rect[64];
        std::snprintf(rect, sizeof rect, " %.0f,%.0f %.0fx%.0f;", w[0].x, w[0].y, w[1].x - w[0].x,
                      w[1].y - w[0].y);
        line += rect;
    }
    line.pop_back();
    return line;
}

std::optional<std::string> Overlay::controlsChange() {
    if (!shown_) return std::nullopt;
    std::string line = "overlay: controls:";
    for (const PanelControl& c : panel_.controls()) {
        char rect[64];
        std::snprintf(rect, sizeof rect, " at %.0f,%.0f %.0fx%.0f;", c.min.x, c.min.y,
                      c.max.x - c.min.x, c.max.y - c.min.y);
        line += " " + c.name + rect;
    }
    line.pop_back();
    if (line == reportedControls_) return std::nullopt;
    reportedControls_ = line;
    return line;
}

}  // namespace crystals
