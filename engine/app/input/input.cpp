#include "app/input/input.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "scene/scene.hpp"

namespace crystals {
namespace {

struct NamedKey {
    const char* name;
    int key;
};

constexpr NamedKey kNamedKeys[] = {
    {"Escape", GLFW_KEY_ESCAPE}, {"F11", GLFW_KEY_F11},     {"F12", GLFW_KEY_F12},
    {"Up", GLFW_KEY_UP},         {"Down", GLFW_KEY_DOWN},   {"Left", GLFW_KEY_LEFT},
    {"Right", GLFW_KEY_RIGHT},   {"Space", GLFW_KEY_SPACE}, {"Enter", GLFW_KEY_ENTER},
    {"Tab", GLFW_KEY_TAB},
};

// The gamepad button of each kCrystals entry.
constexpr int kCrystalButtons[] = {GLFW_GAMEPAD_BUTTON_A, GLFW_GAMEPAD_BUTTON_X,
                                   GLFW_GAMEPAD_BUTTON_B};
static_assert(std::size(kCrystalButtons) == kCrystals.size());
constexpr int kOverlayButton = GLFW_GAMEPAD_BUTTON_Y;

bool held(const std::set<int>& keys, int a, int b) {
    return keys.count(a) > 0 || keys.count(b) > 0;
}

}  // namespace

KeyCommand commandForKey(int key) {
    using Kind = KeyCommand::Kind;
    // GLFW's key codes for letters are their ASCII codes.
    if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z)
        if (const auto crystal = crystalForKey(static_cast<char>(key)))
            return {Kind::Animate, kCrystals[*crystal].key};
    switch (key) {
        case GLFW_KEY_P:
        case GLFW_KEY_F12:
            return {Kind::Screenshot};
        case GLFW_KEY_F11:
            return {Kind::ToggleFullscreen};
        case GLFW_KEY_TAB:
            return {Kind::ToggleOverlay};
        case GLFW_KEY_ESCAPE:
            return {Kind::Quit};
        default:
            break;
    }
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) return {Kind::ToggleEffect, 0, key - GLFW_KEY_1};
    if (key >= GLFW_KEY_KP_1 && key <= GLFW_KEY_KP_9)
        return {Kind::ToggleEffect, 0, key - GLFW_KEY_KP_1};
    return {};
}

std::optional<int> glfwKeyForName(std::string_view name) {
    // GLFW's key codes for letters and digits are their ASCII codes.
    if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return GLFW_KEY_A + (name[0] - 'A');
    if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
    for (const NamedKey& k : kNamedKeys)
        if (name == k.name) return k.key;
    return std::nullopt;
}

float applyDeadZone(float value, float zone) {
    const float magnitude = std::abs(value);
    if (!(magnitude > zone)) return 0.0f;
    return std::copysign(std::min((magnitude - zone) / (1.0f - zone), 1.0f), value);
}

void InputState::key(int key, bool pressed) {
    if (pressed)
        held_.insert(key);
    else
        held_.erase(key);
}

Motion InputState::keyboardMotion() const {
    Motion m;
    m.forward =
        float(held(held_, GLFW_KEY_UP, GLFW_KEY_W)) - float(held(held_, GLFW_KEY_DOWN, GLFW_KEY_S));
    m.right = float(held(held_, GLFW_KEY_RIGHT, GLFW_KEY_D)) -
              float(held(held_, GLFW_KEY_LEFT, GLFW_KEY_A));
    return m;
}

void InputState::mouseButton(bool leftPressed) {
    dragging_ = leftPressed;
}

glm::vec2 InputState::cursor(glm::dvec2 position, glm::uvec2 window) {
    const glm::dvec2 delta = position - cursor_;
    cursor_ = position;
    if (!dragging_ || window.x == 0 || window.y == 0) return glm::vec2(0.0f);
    // The view follows the cursor: right turns right (negative yaw about +Y), up looks up
    // (window y grows downwards).
    return {-float(delta.x / window.x) * kDragTurnRadians,
            -float(delta.y / window.y) * kDragTurnRadians};
}

void addGamepadState(const unsigned char (&buttons)[15], const float (&axes)[6],
                     GamepadButtonsDown& down, GamepadSample& sample) {
    // Stick y grows downwards: pushing up moves forward and looks up.
    sample.move.forward += -applyDeadZone(axes[GLFW_GAMEPAD_AXIS_LEFT_Y]);
    sample.move.right += applyDeadZone(axes[GLFW_GAMEPAD_AXIS_LEFT_X]);
    sample.turn.x += -applyDeadZone(axes[GLFW_GAMEPAD_AXIS_RIGHT_X]);
    sample.turn.y += -applyDeadZone(axes[GLFW_GAMEPAD_AXIS_RIGHT_Y]);
    for (size_t i = 0; i < kCrystals.size(); ++i) {
        const bool now = buttons[kCrystalButtons[i]] == GLFW_PRESS;
        if (now && !down[i]) sample.buttons[i] = true;
        down[i] = now;
    }
    const bool overlayNow = buttons[kOverlayButton] == GLFW_PRESS;
    if (overlayNow && !down.back()) sample.toggleOverlay = true;
    down.back() = overlayNow;
}

GamepadSample Gamepads::poll() {
    GamepadSample sample;
    for (int jid = GLFW_JOYSTICK_1; jid <= GLFW_JOYSTICK_LAST; ++jid) {
        auto& down = down_[static_cast<size_t>(jid)];
        GLFWgamepadstate state;
        if (!glfwJoystickIsGamepad(jid) || !glfwGetGamepadState(jid, &state)) {
            down = {};
            continue;
        }
        addGamepadState(state.buttons, state.axes, down, sample);
    }
    sample.move.forward = std::clamp(sample.move.forward, -1.0f, 1.0f);
    sample.move.right = std::clamp(sample.move.right, -1.0f, 1.0f);
    sample.turn = glm::clamp(sample.turn, -1.0f, 1.0f);
    return sample;
}

}  // namespace crystals
