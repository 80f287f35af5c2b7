// The free camera of the original: position, view direction, moves refused outside the
// radius-9 sphere, turns from mouse drags or sticks.
#pragma once

#include <glm/glm.hpp>

namespace crystals {

inline constexpr float kCameraLimitRadius = 9.0f;
inline constexpr float kMoveSpeed = 6.0f;  // units/s: 0.1 per frame at 60 Hz
// Default vertical field of view: the framing of the original's screenshots (it passed 45 as
// radians, which GLM wrapped to about 58.3 degrees).
inline constexpr float kDefaultFovDegrees = 58.3f;
inline constexpr float kNear = 0.1f;
inline constexpr float kFar = 10.0f;

struct Camera {
    glm::vec3 position{-1.5f, 1.3f, -0.81f};
    // Need not be normalised (viewMatrix normalises, tiny vectors too); any direction works,
    // straight up or down included (up is then replaced by one not parallel to it).
    glm::vec3 direction{0.7f, -0.5f, 0.5f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
};

glm::mat4 viewMatrix(const Camera& camera);
// The view matrix with its translation removed (for the skybox).
glm::mat4 rotationOnlyView(const Camera& camera);

// Moves by `forward` along the view direction and `right` sideways (units). Returns false and
// leaves the camera unchanged when the new position would leave the limit sphere.
bool moveCamera(Camera& camera, float forward, float right);
// Turns the view direction by yaw (about world up) and pitch (about the camera's right axis),
// radians; pitch is clamped short of straight up or down.
void turnCamera(Camera& camera, float yaw, float pitch);

}  // namespace crystals
