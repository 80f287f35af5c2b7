// The overlay of a run, headless or in the window: shown or hidden, its frame-time history,
// the data it shows (OverlayData, rebuilt every frame from what that frame is recorded with)
// and its ImGui panel.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "app/overlay/overlay_data.hpp"
#include "app/overlay/overlay_panel.hpp"
#include "cli/options.hpp"
#include "render/renderer.hpp"

namespace crystals {

class Overlay {
  public:
    // `window`: the window's controls apply (vsync); shown at start with --overlay.
    Overlay(const Options& o, std::string device, bool window);

    OverlayAtlas atlas() const { return panel_.atlas(); }
    bool shown() const { return shown_; }
    // What the vsync box shows: on or off, and why it cannot be switched (empty: it can).
    void setVsync(bool on, std::string locked) {
        data_.vsync = on;
        data_.vsyncLocked = std::move(locked);
    }
    void toggle() { shown_ = !shown_; }

    // Records the frame's interval and, when shown, builds the panel for `frame` (which must
    // be the state that frame is recorded with); returns its draw lists and atlas updates,
    // null when hidden.
    const OverlayFrame* build(const SceneState& scene, const FrameState& frame, float fovDegrees,
                              const Renderer& renderer, float frameMs, const OverlayInput& input,
                              OverlayActions& actions);
    // A range that starts at frame `count` (--first-frame): the frames before it enter the
    // history as if drawn, so that a piece's panel equals the same frame's in one whole run.
    void recordEarlierFrames(uint32_t count, float frameMs);
    // The data the last shown panel was built from.
    const OverlayData& data() const { return data_; }
    // `point` (frame pixels from the top left) is on the shown panel: clicks and drags there
    // are the panel's, not the camera's.
    bool covers(glm::vec2 point) const { return shown_ && panel_.covers(point); }
    // After a shown build whose scale or frame size differs from the last one reported: a
    // line for the log with the panel's scale and windows, e.g. "overlay: scale 2.00 in
    // 1280x720: 0,0 500x720; 780,0 500x354" (the window tests read it); else nullopt.
    std::optional<std::string> layoutChange();
    // After a shown build whose controls moved since the last line: a line for the log with
    // each control's rectangle, e.g. "overlay: controls: F at 8,27 36x19; ...; vsync at
    // 1038,171 81x19" (the window tests click there); else nullopt.
    std::optional<std::string> controlsChange();

  private:
    OverlayPanel panel_;
    OverlayData data_;
    FrameHistory history_;
    bool shown_;
    std::optional<std::pair<float, glm::vec2>> reported_;  // the last layoutChange's
    std::string reportedControls_;                         // the last controlsChange's
};

}  // namespace crystals
