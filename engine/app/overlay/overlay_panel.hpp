// The overlay's panel with Dear ImGui: built each frame from OverlayData alone, laid out at
// the left of the frame, scaled by the window's content scale. It owns the ImGui context; the
// draw lists it returns are drawn by render/passes/overlay_pass.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/overlay/overlay_data.hpp"
#include "app/overlay/overlay_font.hpp"
#include "app/overlay/overlay_text_runs.hpp"
#include "core/non_copyable.hpp"
#include "render/overlay_frame.hpp"
#include "render/programs/chain_edit.hpp"

struct ImGuiContext;
struct ImDrawData;

namespace crystals {

struct OverlayInput {
    glm::vec2 displaySize{1.0f};     // the frame's pixels
    float contentScale = 1.0f;       // the window's (HiDPI); 1 headless
    float deltaSeconds = 1.0f / 60;  // since the last frame
    std::optional<glm::vec2> mouse;  // frame pixels from the top left; none headless
    bool mouseDown = false;          // the left button
};

// What the user asked for on the panel this frame.
struct OverlayActions {
    std::optional<size_t> trigger;       // a crystal's button (index in kCrystals)
    std::optional<size_t> toggleEffect;  // an effect's checkbox (index in the chain)
    std::optional<float> fovDegrees;     // the field-of-view slider moved
    std::optional<ChainEdit> chainEdit;  // an effect moved or removed, a built-in appended
    std::optional<uint32_t> samples;     // an MSAA choice (samples per pixel)
    std::optional<UniformMove> uniform;  // an effect's uniform slider moved
    bool toggleVsync = false;
    bool vsyncLockedClicked = false;  // the disabled vsync box: the app says why
};

// A control of a build: its name ("F", "normal emerald", "field of view", "effect 2 down",
// "effect 2 box", "effect 2 gain" (a uniform's slider), "add", "add blur" while the combo is open,
// "MSAA 4x", "vsync") and its rectangle in frame pixels.
struct PanelControl {
    std::string name;
    glm::vec2 min, max;
};

class OverlayPanel : NonMovable {
  public:
    OverlayPanel();
    ~OverlayPanel();

    // The font atlas for the renderer (RendererConfig::overlayAtlas).
    const OverlayAtlas& atlas() const { return font_.atlas; }
    // Builds this frame's panel, its text in runs; it stays valid until the next build.
    const OverlayFrame* build(const OverlayData& data, const OverlayInput& input,
                              OverlayActions& actions);
    // After a build: `point` (frame pixels from the top left) is on one of its windows.
    bool covers(glm::vec2 point) const;
    // The last build's layout: its scale (the content scale), the frame's size and its
    // windows' rectangles (min, max in frame pixels).
    float scale() const { return scale_; }
    glm::vec2 displaySize() const { return displaySize_; }
    const std::vector<std::array<glm::vec2, 2>>& windows() const { return windows_; }
    const std::vector<PanelControl>& controls() const { return controls_; }

  private:
    void applyScale(float scale);
    void layOut(const OverlayData& data, const OverlayInput& input, OverlayActions& actions);
    void noteWindow();  // inside Begin/End: remembers that window's rectangle

    ImGuiContext* context_;
    OutlinedFont font_;
    std::optional<OverlayTextRuns> runs_;
    OverlayFrame frame_;
    float scale_ = 0.0f;
    glm::vec2 displaySize_{0.0f};
    bool built_ = false;
    std::array<bool, kCrystals.size()> showNormal_{};
    std::vector<std::array<glm::vec2, 2>> windows_;  // the last build's windows: min, max
    std::vector<PanelControl> controls_;
};

}  // namespace crystals
