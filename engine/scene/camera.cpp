// Camera maths: the view matrix (any direction, straight up or down included), the skybox's
// rotation-only view, moves limited to the radius-9 sphere and yaw/pitch turns that never reach the
// vertical.
#include "scene/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace crystals {
namespace {

// Kept short of +-90 degrees so the direction never becomes parallel to up (lookAt degenerates).
constexpr float kMaxElevation = glm::radians(89.0f);

// The unit vector along `v`, scaled first by its largest component so that tiny (subnormal)
// vectors, whose squared length underflows, normalise too; `fallback` for zero or non-finite.
glm::vec3 unitOr(glm::vec3 v, glm::vec3 fallback) {
    const float largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(largest > 0.0f) || !std::isfinite(largest)) return fallback;
    return glm::normalize(v / largest);
}

glm::vec3 forwardOf(const Camera& camera) {
    return unitOr(camera.direction, glm::vec3(0, 0, -1));
}

// The up vector for lookAt: the camera's own, unless it is (nearly) parallel to the direction
// (looking straight up or down), then world Z, or X where the direction is along Z.
glm::vec3 upFor(const Camera& camera, glm::vec3 forward) {
    const glm::vec3 up = unitOr(camera.up, glm::vec3(0, 1, 0));
    if (glm::length(glm::cross(forward, up)) > 1e-3f) return up;
    return std::abs(forward.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
}

glm::vec3 rightOf(const Camera& camera) {
    const glm::vec3 forward = forwardOf(camera);
    return glm::normalize(glm::cross(forward, upFor(camera, forward)));
}

}  // namespace

glm::mat4 viewMatrix(const Camera& camera) {
    const glm::vec3 forward = forwardOf(camera);
    return glm::lookAt(camera.position, camera.position + forward, upFor(camera, forward));
}

glm::mat4 rotationOnlyView(const Camera& camera) {
    return glm::mat4(glm::mat3(viewMatrix(camera)));
}

bool moveCamera(Camera& camera, float forward, float right) {
    const glm::vec3 next = camera.position + forward * forwardOf(camera) + right * rightOf(camera);
    if (!(glm::length(next) <= kCameraLimitRadius)) return false;
    camera.position = next;
    return true;
}

void turnCamera(Camera& camera, float yaw, float pitch) {
    const glm::vec3 up = unitOr(camera.up, glm::vec3(0, 1, 0));
    const glm::vec3 direction = forwardOf(camera);
    // Work in (azimuth, elevation) about world up: yaw adds to the azimuth, pitch to the
    // elevation, which is then clamped.
    const float elevation = std::asin(std::clamp(glm::dot(direction, up), -1.0f, 1.0f));
    glm::vec3 flat = direction - glm::dot(direction, up) * up;
    if (glm::length(flat) < 1e-6f) {
        // Looking straight up or down (only possible if set so from outside): any azimuth.
        flat = std::abs(up.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
        flat = glm::normalize(flat - glm::dot(flat, up) * up);
    }
    flat = glm::normalize(flat);
    // Yaw about up, by Rodrigues' formula (flat is perpendicular to up).
    const glm::vec3 side = glm::cross(up, flat);
    const glm::vec3 turned = std::cos(yaw) * flat + std::sin(yaw) * side;
    const float newElevation = std::clamp(elevation + pitch, -kMaxElevation, kMaxElevation);
    camera.direction = std::cos(newElevation) * turned + std::sin(newElevation) * up;
}

}  // namespace crystals
