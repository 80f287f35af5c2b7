// Keyboard, mouse and gamepad turned into the demo's actions: what a key does, which keys are
// held (movement), left-button drags (turns) and gamepad sticks and buttons, through GLFW's
// gamepad API so that every pad of its mapping database works.
#pragma once

#include <array>
#include <optional>
#include <set>
#include <string_view>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace crystals {

inline constexpr float kStickDeadZone = 0.25f;
// A full window width (or height) of drag turns the view by 45 degrees, as in the original.
inline constexpr float kDragTurnRadians = glm::radians(45.0f);
// A stick held fully over turns the view at 90 degrees per second (times the sensitivity).
inline constexpr float kStickTurnRadiansPerSecond = glm::radians(90.0f);

struct KeyCommand {
    enum class Kind {
        None,
        Animate,
        ToggleEffect,
        Screenshot,
        ToggleFullscreen,
        ToggleOverlay,
        Quit
    };
    Kind kind = Kind::None;
    char animation = 0;  // Animate: a kCrystals key (pressKey's keys)
    int effect = 0;      // ToggleEffect: index in the chain, from 0 (key 1)
};

// What pressing `glfwKey` does (movement keys act while held, not here).
KeyCommand commandForKey(int glfwKey);
// The GLFW key of a --script key name (cli/script_keys.hpp); nullopt if unknown.
std::optional<int> glfwKeyForName(std::string_view name);

// A stick axis with the dead zone removed and the rest rescaled to 0..1, so motion starts
// smoothly at the edge of the zone.
float applyDeadZone(float value, float zone = kStickDeadZone);

// Movement along the view (forward) and sideways (right), each -1..1, or turn rates.
struct Motion {
    float forward = 0.0f, right = 0.0f;
};

// What the keyboard holds and the mouse drags; fed by the GLFW callbacks and by --script.
class InputState {
  public:
    void key(int glfwKey, bool pressed);
    // Up/W forward, Down/S back, Right/D and Left/A strafe.
    Motion keyboardMotion() const;

    void mouseButton(bool leftPressed);
    // Returns the (yaw, pitch) turn, radians, that the cursor's move gives while dragging;
    // `window` is the window size in the cursor's units.
    glm::vec2 cursor(glm::dvec2 position, glm::uvec2 window);
    glm::dvec2 cursorPosition() const { return cursor_; }

  private:
    std::set<int> held_;
    bool dragging_ = false;
    glm::dvec2 cursor_{0.0};
};

// One gamepad's sample, already through the dead zone.
struct GamepadSample {
    Motion move;           // left stick
    glm::vec2 turn{0.0f};  // right stick: yaw, pitch rates, -1..1
    // A, X, B: one per kCrystals entry, in order (emerald, polyhedron, torus knot).
    std::array<bool, kCrystals.size()> buttons{};
    bool toggleOverlay = false;  // Y: shows or hides the overlay, as Tab
};

// Which of a pad's buttons were down at its last sample: A, X, B, then Y.
using GamepadButtonsDown = std::array<bool, kCrystals.size() + 1>;

// Adds one pad's state (GLFW's mapping: GLFWgamepadstate's buttons and axes) to `sample`:
// sticks through the dead zone, buttons as presses against `down`, which it updates.
void addGamepadState(const unsigned char (&buttons)[15], const float (&axes)[6],
                     GamepadButtonsDown& down, GamepadSample& sample);

// Polls every connected gamepad (plugged in before or after start). Buttons report presses:
// true on the frame a button goes down on any pad.
class Gamepads {
  public:
    GamepadSample poll();

  private:
    std::array<GamepadButtonsDown, 16> down_{};  // per joystick id
};

}  // namespace crystals
