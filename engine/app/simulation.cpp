#include "app/simulation.hpp"

#include <cctype>

#include "render/gl_conventions.hpp"
#include "scene/scene.hpp"

namespace crystals {

bool pressKey(SceneState& scene, char key, double now) {
    const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(key)));
    for (size_t i = 0; i < kCrystals.size(); ++i)
        if (kCrystals[i].key == upper)
            return trigger(scene.animations[i], kCrystals[i].animation, now);
    return false;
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
