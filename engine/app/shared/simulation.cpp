#include "app/shared/simulation.hpp"

#include "render/gl_conventions.hpp"

namespace crystals {

bool triggerCrystal(SceneState& scene, size_t crystal, double now) {
    return trigger(scene.animations[crystal], kCrystals[crystal].animation, now);
}

bool pressKey(SceneState& scene, char key, double now) {
    const auto crystal = crystalForKey(key);
    return crystal && triggerCrystal(scene, *crystal, now);
}

FrameState makeFrameState(const SceneState& scene, double time, uint32_t frame, uint32_t width,
                          uint32_t height, float fovDegrees) {
    FrameState s;
    s.time = time;
    s.frame = frame;
    s.resolution = {width, height};
    s.eye = scene.camera.position;
    s.view = viewMatrix(scene.camera);
    s.skyView = rotationOnlyView(scene.camera);
    s.projection =
        gl::projection(glm::radians(fovDegrees), float(width) / float(height), kNear, kFar);
    for (size_t i = 0; i < kCrystals.size(); ++i)
        s.models[i] = modelMatrix(kCrystals[i].position,
                                  poseAt(kCrystals[i].animation, scene.animations[i], time));
    return s;
}

}  // namespace crystals
