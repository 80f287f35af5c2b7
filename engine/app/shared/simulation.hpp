// The scene's state over time (animations, camera) and the FrameState it gives each frame.
#pragma once

#include <array>
#include <cstddef>

#include "render/frame_state.hpp"
#include "scene/animation.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace crystals {

// Frames on a fixed clock (headless, and the window under --script): frame k at k/60 s.
inline constexpr double kFixedFrameRate = 60.0;
inline double fixedFrameTime(uint32_t frame) {
    return frame / kFixedFrameRate;
}

struct SceneState {
    std::array<AnimationState, kCrystals.size()> animations{};  // one per kCrystals entry
    Camera camera{};
};

// Starts crystal `crystal`'s animation (an index in kCrystals); false while it runs.
bool triggerCrystal(SceneState& scene, size_t crystal, double now);
// A crystal's key (either case) starts its animation; returns false for other keys and while
// that animation runs.
bool pressKey(SceneState& scene, char key, double now);

FrameState makeFrameState(const SceneState& scene, double time, uint32_t frame, uint32_t width,
                          uint32_t height, float fovDegrees);

}  // namespace crystals
