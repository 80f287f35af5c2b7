// The scene's state over time (animations, camera) and the FrameState it gives each frame.
#pragma once

#include <array>

#include "render/frame_state.hpp"
#include "scene/animation.hpp"
#include "scene/camera.hpp"

namespace crystals {

struct SceneState {
    std::array<AnimationState, 3> animations{};  // one per kCrystals entry
    Camera camera{};
};

// F, G or H (either case) starts its crystal's animation; returns false for other keys and
// while that animation runs.
bool pressKey(SceneState& scene, char key, double now);

FrameState makeFrameState(const SceneState& scene, double time, uint32_t frame, uint32_t width,
                          uint32_t height, float fovDegrees);

}  // namespace crystals
