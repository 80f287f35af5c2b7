// The camera's motion in the window: held keys and the left stick move it, the right stick
// turns it, all per second of the time since the frame before; the sticks are scaled by the
// gamepad sensitivity (-s).
#pragma once

#include "app/input/input.hpp"
#include "scene/camera.hpp"

namespace crystals {

class CameraMotion {
  public:
    explicit CameraMotion(int sensitivityPercent)
        : sensitivity_(static_cast<float>(sensitivityPercent) / 100.0f) {}

    // Moves `camera` for the frame at time `now` (seconds).
    void update(Camera& camera, double now, const Motion& keys, const GamepadSample& pad);

  private:
    float sensitivity_;
    double last_ = 0.0;  // the previous frame's time
};

}  // namespace crystals
