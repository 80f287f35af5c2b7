#include "app/input/camera_motion.hpp"

#include <algorithm>

namespace crystals {

void CameraMotion::update(Camera& camera, double now, const Motion& keys,
                          const GamepadSample& pad) {
    // At most a quarter second, so that a stall does not jump the camera.
    const float dt = static_cast<float>(std::clamp(now - last_, 0.0, 0.25));
    last_ = now;
    const float step = kMoveSpeed * dt;
    if (keys.forward != 0.0f || keys.right != 0.0f)
        moveCamera(camera, keys.forward * step, keys.right * step);
    if (pad.move.forward != 0.0f || pad.move.right != 0.0f)
        moveCamera(camera, pad.move.forward * step * sensitivity_,
                   pad.move.right * step * sensitivity_);
    if (pad.turn != glm::vec2(0.0f))
        turnCamera(camera, pad.turn.x * kStickTurnRadiansPerSecond * dt * sensitivity_,
                   pad.turn.y * kStickTurnRadiansPerSecond * dt * sensitivity_);
}

}  // namespace crystals
