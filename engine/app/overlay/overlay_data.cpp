#include "app/overlay/overlay_data.hpp"

#include <algorithm>

#include "scene/animation.hpp"

namespace crystals {
namespace {

struct TransformText {
    std::string_view transformation, parameter, unit, verb;
};

TransformText describe(AnimationKind kind) {
    switch (kind) {
        case AnimationKind::Translate:
            return {"translation along +Y", "height", "", "translate"};
        case AnimationKind::Scale:
            return {"uniform scaling", "scale factor", "", "scale"};
        case AnimationKind::Rotate:
            return {"rotation about +Y", "angle", " deg", "rotate"};
    }
    return {};
}

// M = T * Ry * S (animation.hpp): the entries each animation moves, [column][row].
std::array<std::array<bool, 4>, 4> changedEntries(AnimationKind kind) {
    std::array<std::array<bool, 4>, 4> c{};
    switch (kind) {
        case AnimationKind::Translate:
            c[3][1] = true;  // the y of the translation column
            break;
        case AnimationKind::Scale:
            c[0][0] = c[1][1] = c[2][2] = true;
            break;
        case AnimationKind::Rotate:
            c[0][0] = c[0][2] = c[2][0] = c[2][2] = true;  // cos and sin of the angle
            break;
    }
    return c;
}

float parameterOf(AnimationKind kind, const Pose& pose) {
    switch (kind) {
        case AnimationKind::Translate:
            return pose.translation.y;
        case AnimationKind::Scale:
            return pose.scale.x;
        case AnimationKind::Rotate:
            return glm::degrees(pose.rotation.y);
    }
    return 0.0f;
}

}  // namespace

void describeScene(OverlayData& data, const SceneState& scene, const FrameState& frame,
                   float fovDegrees) {
    for (size_t i = 0; i < kCrystals.size(); ++i) {
        const CrystalDesc& desc = kCrystals[i];
        CrystalPanel& c = data.crystals[i];
        const TransformText text = describe(desc.animation);
        c.name = desc.name;
        c.key = desc.key;
        c.transformation = text.transformation;
        c.parameter = text.parameter;
        c.unit = text.unit;
        c.verb = text.verb;
        c.value =
            parameterOf(desc.animation, poseAt(desc.animation, scene.animations[i], frame.time));
        c.animating = isRunning(scene.animations[i], desc.animation, frame.time);
        c.model = frame.models[i];
        c.changes = changedEntries(desc.animation);
        c.normalMatrix = normalMatrix(frame.models[i]);
    }
    data.camera.position = frame.eye;
    data.camera.direction = glm::normalize(scene.camera.direction);
    data.camera.view = frame.view;
    data.camera.projection = frame.projection;
    data.camera.fovDegrees = fovDegrees;
}

void FrameHistory::add(float ms) {
    ms_[next_] = ms;
    next_ = (next_ + 1) % ms_.size();
    count_ = std::min(count_ + 1, ms_.size());
}

void FrameHistory::describe(FramePanel& panel) const {
    panel.history.clear();
    float total = 0.0f;
    for (size_t k = 0; k < count_; ++k) {
        const float ms = ms_[(next_ + ms_.size() - count_ + k) % ms_.size()];
        panel.history.push_back(ms);
        total += ms;
    }
    panel.frameMs = count_ ? panel.history.back() : 0.0f;
    panel.framesPerSecond = total > 0.0f ? 1000.0f * float(count_) / total : 0.0f;
}

}  // namespace crystals
