// The three animations as functions of time since their trigger, and the report's matrices
// written out element by element (glm is column-major: m[column][row]).
#include "scene/animation.hpp"

#include <cmath>

namespace crystals {
namespace {

constexpr double kTwoPi = 6.283185307179586476925;

// Elapsed time in [0, duration) while running, nullopt otherwise.
std::optional<double> elapsed(const AnimationState& state, AnimationKind kind, double now) {
    if (!state.start || now < *state.start) return std::nullopt;
    const double t = now - *state.start;
    if (t >= animationDuration(kind)) return std::nullopt;
    return t;
}

}  // namespace

double animationDuration(AnimationKind kind) {
    switch (kind) {
        case AnimationKind::Translate:
            return 1.0;  // 0.5 s up at 2 u/s, 0.5 s down
        case AnimationKind::Scale:
            return 2.0;  // 1 s down to 0, 1 s back up to 1
        case AnimationKind::Rotate:
            return 1.0;  // one turn
    }
    return 0.0;
}

bool isRunning(const AnimationState& state, AnimationKind kind, double now) {
    return elapsed(state, kind, now).has_value();
}

bool trigger(AnimationState& state, AnimationKind kind, double now) {
    if (isRunning(state, kind, now)) return false;
    state.start = now;
    return true;
}

Pose poseAt(AnimationKind kind, const AnimationState& state, double now) {
    Pose pose;  // the rest pose
    const auto t = elapsed(state, kind, now);
    if (!t) return pose;
    switch (kind) {
        case AnimationKind::Translate: {
            constexpr double kSpeed = 2.0;  // units/s: the original's 2/60 per frame at 60 Hz
            const double y = *t <= 0.5 ? kSpeed * *t : kSpeed * (1.0 - *t);
            pose.translation.y = static_cast<float>(y);
            break;
        }
        case AnimationKind::Scale: {
            const double s = *t <= 1.0 ? 1.0 - *t : *t - 1.0;
            pose.scale = glm::vec3(static_cast<float>(s));
            break;
        }
        case AnimationKind::Rotate:
            pose.rotation.y = static_cast<float>(kTwoPi * *t);
            break;
    }
    return pose;
}

glm::mat4 translationMatrix(glm::vec3 t) {
    glm::mat4 m(1.0f);
    m[3][0] = t.x;  // row 0, column 3
    m[3][1] = t.y;
    m[3][2] = t.z;
    return m;
}

glm::mat4 scaleMatrix(glm::vec3 s) {
    glm::mat4 m(1.0f);
    m[0][0] = s.x;
    m[1][1] = s.y;
    m[2][2] = s.z;
    return m;
}

namespace {

// A rotation by `radians` in the plane of axes `from` and `to`, turning `from` towards `to`:
// columns `from` and `to` of the identity become (c, s) and (-s, c) in those rows.
glm::mat4 planeRotation(int from, int to, float radians) {
    const float c = std::cos(radians), s = std::sin(radians);
    glm::mat4 m(1.0f);
    m[from][from] = c;
    m[from][to] = s;
    m[to][from] = -s;
    m[to][to] = c;
    return m;
}

}  // namespace

glm::mat4 rotationX(float radians) {
    return planeRotation(1, 2, radians);
}

glm::mat4 rotationY(float radians) {
    return planeRotation(2, 0, radians);
}

// The report prints its third factor with the X pattern again (cos/sin in rows 1-2), a typo:
// a rotation about Z turns the X-Y plane, as here.
glm::mat4 rotationZ(float radians) {
    return planeRotation(0, 1, radians);
}

glm::mat4 modelMatrix(glm::vec3 base, const Pose& pose) {
    return translationMatrix(base + pose.translation) * rotationX(pose.rotation.x) *
           rotationY(pose.rotation.y) * rotationZ(pose.rotation.z) * scaleMatrix(pose.scale);
}

glm::mat3 normalMatrix(const glm::mat4& model) {
    return glm::mat3(glm::transpose(glm::inverse(model)));
}

}  // namespace crystals
