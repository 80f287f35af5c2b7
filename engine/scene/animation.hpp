// Time-based animations at the original's speeds (its per-frame steps at 60 Hz), and the model
// matrix M = T * Rx * Ry * Rz * S of the report.
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace crystals {

// Translate: up at 2 units/s to y = 1, back down at the same speed (1 s in all).
// Scale: 1 -> 0 -> 1 linearly over 2 s. Rotate: one full turn about +Y in 1 s.
double animationDuration(AnimationKind kind);

// When the animation started, if it was ever triggered.
struct AnimationState {
    std::optional<double> start;
};

bool isRunning(const AnimationState& state, AnimationKind kind, double now);
// Starts the animation at `now`; ignored (returns false) while it is still running.
bool trigger(AnimationState& state, AnimationKind kind, double now);

struct Pose {
    glm::vec3 translation{0.0f};
    glm::vec3 rotation{0.0f};  // radians about X, Y, Z
    glm::vec3 scale{1.0f};
};

// The pose at `now`: exactly the rest pose before the start and once the duration has passed.
Pose poseAt(AnimationKind kind, const AnimationState& state, double now);

glm::mat4 translationMatrix(glm::vec3 t);
glm::mat4 scaleMatrix(glm::vec3 s);
glm::mat4 rotationX(float radians);
glm::mat4 rotationY(float radians);
glm::mat4 rotationZ(float radians);
// T(base + pose.translation) * Rx * Ry * Rz * S.
glm::mat4 modelMatrix(glm::vec3 base, const Pose& pose);
// The inverse transpose of the model's upper 3x3: what normals are transformed by.
glm::mat3 normalMatrix(const glm::mat4& model);

}  // namespace crystals
