// Camera maths: the view matrix, the skybox's rotation-only view, moves limited to the radius-9
// sphere and yaw/pitch turns that never reach the vertical.
#include "scene/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace crystals {
namespace {

// Kept short of +-90 degrees so the direction never becomes parallel to up (lookAt degenerates).
constexpr float kMaxElevation = glm::radians(89.0f);

glm::vec3 rightOf(const Camera& camera) {
    return glm::normalize(glm::cross(glm::normalize(camera.direction), camera.up));
}

}  // namespace

glm::mat4 viewMatrix(const Camera& camera) {
    return glm::lookAt(camera.position, camera.position + glm::normalize(camera.direction),
                       camera.up);
}

glm::mat4 rotationOnlyView(const Camera& camera) {
    return glm::mat4(glm::mat3(viewMatrix(camera)));
}

bool moveCamera(Camera& camera, float forward, float right) {
    const glm::vec3 next =
        camera.position + forward * glm::normalize(camera.direction) + right * rightOf(camera);
    if (!(glm::length(next) <= kCameraLimitRadius)) return false;
    camera.position = next;
    return true;
}

void turnCamera(Camera& camera, float yaw, float pitch) {
    const glm::vec3 up = glm::normalize(camera.up);
    const glm::vec3 direction = glm::normalize(camera.direction);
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
