// What the overlay shows, as plain data: the panel (app/overlay/overlay_panel) is built from it and
// from nothing else, so tests read the numbers here rather than from pixels. The matrices are
// the very ones the frame is recorded with (FrameState).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "app/overlay/overlay_uniforms.hpp"
#include "app/shared/simulation.hpp"

namespace crystals {

// Frames the frame-time plot covers.
inline constexpr size_t kFrameHistory = 240;

struct CrystalPanel {
    std::string_view name;            // kCrystals[i].name
    char key = 0;                     // what starts it (F, G, H)
    std::string_view transformation;  // "translation along +Y", ...
    std::string_view parameter;       // "height", "scale factor", "angle"
    std::string_view unit;            // after the value: "" or " deg"
    std::string_view verb;            // the button's word: "translate", "scale", "rotate"
    float value = 0.0f;               // the parameter now (the angle in degrees)
    bool animating = false;
    glm::mat4 model{1.0f};
    // The entries the transformation changes, [column][row] as glm indexes them.
    std::array<std::array<bool, 4>, 4> changes{};
    glm::mat3 normalMatrix{1.0f};
};

struct CameraPanel {
    glm::vec3 position{0.0f}, direction{0.0f, 0.0f, -1.0f};
    glm::mat4 view{1.0f}, projection{1.0f};
    float fovDegrees = 0.0f;
};

struct FramePanel {
    std::string device;
    float frameMs = 0.0f;          // the last frame's interval
    float framesPerSecond = 0.0f;  // over the plotted frames
    std::vector<float> history;    // the last kFrameHistory intervals (ms), oldest first
    bool fixedClock = false;       // headless and --script: frame k at k/60 s
};

struct EffectPanel {
    std::string label;
    bool enabled = true;
    std::vector<UniformSlider> sliders;  // its own uniforms (app/overlay/overlay_uniforms.hpp)
};

struct OverlayData {
    std::array<CrystalPanel, kCrystals.size()> crystals{};
    CameraPanel camera;
    FramePanel frame;
    std::vector<EffectPanel> effects;
    std::vector<std::string> builtins;   // the built-in effects the chain can have appended
    uint32_t samples = 1;                // MSAA samples per pixel
    std::vector<uint32_t> sampleCounts;  // the choices: what the device renders with
    bool vsync = true;
    std::string vsyncLocked;  // why vsync cannot be switched here; empty when it can
    // Headless: no mouse can scroll the panels, so they draw no scroll bar (whose look also
    // changed between Dear ImGui 1.86 and 1.90, and a headless frame is to be the same
    // picture whichever Debian built it).
    bool scrollBars = true;
};

// The crystals' and the camera's part, from the scene and the frame about to be recorded.
void describeScene(OverlayData& data, const SceneState& scene, const FrameState& frame,
                   float fovDegrees);

// The last kFrameHistory frame intervals.
class FrameHistory {
  public:
    void add(float ms);
    // Fills frameMs, framesPerSecond and history.
    void describe(FramePanel& panel) const;

  private:
    std::array<float, kFrameHistory> ms_{};
    size_t count_ = 0, next_ = 0;
};

}  // namespace crystals
