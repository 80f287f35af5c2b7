// The input mapping, without a window: what each key does, the --script key names, the dead
// zone, held keys, the drag turn (a full window width or height is 45 degrees) and a gamepad's
// state as GLFW's gamepad API gives it (no pad can be plugged into Xvfb: the state is made here).
#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/input/input.hpp"
#include "cli/script_keys.hpp"

namespace {

using crystals::KeyCommand;
using Kind = crystals::KeyCommand::Kind;

TEST(Input, KeysMapToTheirCommands) {
    EXPECT_EQ(crystals::commandForKey(GLFW_KEY_F).kind, Kind::Animate);
    EXPECT_EQ(crystals::commandForKey(GLFW_KEY_F).animation, 'F');
    EXPECT_EQ(crystals::commandForKey(GLFW_KEY_G).animation, 'G');
    EXPECT_EQ(crystals::commandForKey(GLFW_KEY_H).animation, 'H');
    EXPECT_EQ(crystals::commandForKey(GLFW_KEY_P).kind, Kind::Screenshot);
    EXPECT_EQ(crystals::commandForKey(GLFW_KEY_F12).kind, Kind::Screenshot);
    EXPECT_EQ(crystals::commandForKey(GLFW_KEY_F11).kind, Kind::ToggleFullscreen);
    EXPECT_EQ(crystals::commandForKey(GLFW_KEY_ESCAPE).kind, Kind::Quit);
    EXPECT_EQ(crystals::commandForKey(GLFW_KEY_TAB).kind, Kind::ToggleOverlay);
    const KeyCommand one = crystals::commandForKey(GLFW_KEY_1);
    EXPECT_EQ(one.kind, Kind::ToggleEffect);
    EXPECT_EQ(one.effect, 0);
    EXPECT_EQ(crystals::commandForKey(GLFW_KEY_9).effect, 8);
    EXPECT_EQ(crystals::commandForKey(GLFW_KEY_KP_3).effect, 2);
    EXPECT_EQ(crystals::commandForKey(GLFW_KEY_0).kind, Kind::None);
    EXPECT_EQ(crystals::commandForKey(GLFW_KEY_UP).kind, Kind::None);  // held, not pressed
}

TEST(Input, EveryScriptKeyNameHasAGlfwKey) {
    for (const char* name : crystals::scriptKeyNames())
        EXPECT_TRUE(crystals::glfwKeyForName(name).has_value()) << name;
    EXPECT_EQ(crystals::glfwKeyForName("Escape"), GLFW_KEY_ESCAPE);
    EXPECT_EQ(crystals::glfwKeyForName("F"), GLFW_KEY_F);
    EXPECT_EQ(crystals::glfwKeyForName("1"), GLFW_KEY_1);
    EXPECT_EQ(crystals::glfwKeyForName("Tab"), GLFW_KEY_TAB);
    EXPECT_FALSE(crystals::glfwKeyForName("f").has_value());
    EXPECT_FALSE(crystals::glfwKeyForName("Home").has_value());
}

TEST(Input, DeadZoneIsAQuarterAndRescales) {
    EXPECT_EQ(crystals::applyDeadZone(0.0f), 0.0f);
    EXPECT_EQ(crystals::applyDeadZone(0.25f), 0.0f);
    EXPECT_EQ(crystals::applyDeadZone(-0.2f), 0.0f);
    EXPECT_NEAR(crystals::applyDeadZone(0.625f), 0.5f, 1e-6f);
    EXPECT_NEAR(crystals::applyDeadZone(-1.0f), -1.0f, 1e-6f);
    EXPECT_NEAR(crystals::applyDeadZone(1.2f), 1.0f, 1e-6f);
}

TEST(Input, HeldKeysMoveAndStrafe) {
    crystals::InputState input;
    EXPECT_EQ(input.keyboardMotion().forward, 0.0f);
    input.key(GLFW_KEY_UP, true);
    input.key(GLFW_KEY_A, true);
    EXPECT_EQ(input.keyboardMotion().forward, 1.0f);
    EXPECT_EQ(input.keyboardMotion().right, -1.0f);
    input.key(GLFW_KEY_S, true);  // forward and back cancel
    EXPECT_EQ(input.keyboardMotion().forward, 0.0f);
    input.key(GLFW_KEY_UP, false);
    input.key(GLFW_KEY_S, false);
    input.key(GLFW_KEY_A, false);
    input.key(GLFW_KEY_RIGHT, true);
    EXPECT_EQ(input.keyboardMotion().forward, 0.0f);
    EXPECT_EQ(input.keyboardMotion().right, 1.0f);
}

TEST(Input, DragAcrossTheWindowTurns45Degrees) {
    crystals::InputState input;
    const glm::uvec2 window{640, 360};
    EXPECT_EQ(input.cursor({100, 100}, window), glm::vec2(0.0f));  // not dragging
    input.mouseButton(true);
    const glm::vec2 turn = input.cursor({740, 100}, window);  // a full width to the right
    EXPECT_NEAR(turn.x, -glm::radians(45.0f), 1e-6f);         // turns right
    EXPECT_NEAR(turn.y, 0.0f, 1e-6f);
    const glm::vec2 up = input.cursor({740, 10}, window);  // a quarter height up
    EXPECT_NEAR(up.y, glm::radians(45.0f) * 0.25f, 1e-6f);
    input.mouseButton(false);
    EXPECT_EQ(input.cursor({0, 0}, window), glm::vec2(0.0f));
}

// A released pad, with GLFW's gamepad layout.
GLFWgamepadstate releasedPad() {
    GLFWgamepadstate pad{};
    for (unsigned char& b : pad.buttons) b = GLFW_RELEASE;
    return pad;
}

TEST(Gamepad, YTogglesTheOverlayOncePerPress) {
    crystals::GamepadButtonsDown down{};
    GLFWgamepadstate pad = releasedPad();
    pad.buttons[GLFW_GAMEPAD_BUTTON_Y] = GLFW_PRESS;
    crystals::GamepadSample first, held, released, again;
    crystals::addGamepadState(pad.buttons, pad.axes, down, first);
    EXPECT_TRUE(first.toggleOverlay);
    crystals::addGamepadState(pad.buttons, pad.axes, down, held);
    EXPECT_FALSE(held.toggleOverlay) << "a held Y toggled the overlay again";
    pad.buttons[GLFW_GAMEPAD_BUTTON_Y] = GLFW_RELEASE;
    crystals::addGamepadState(pad.buttons, pad.axes, down, released);
    EXPECT_FALSE(released.toggleOverlay);
    pad.buttons[GLFW_GAMEPAD_BUTTON_Y] = GLFW_PRESS;
    crystals::addGamepadState(pad.buttons, pad.axes, down, again);
    EXPECT_TRUE(again.toggleOverlay);
    for (bool b : first.buttons) EXPECT_FALSE(b) << "Y also animated a crystal";
}

TEST(Gamepad, AXBAnimateTheEmeraldThePolyhedronAndTheTorusKnot) {
    const int buttons[] = {GLFW_GAMEPAD_BUTTON_A, GLFW_GAMEPAD_BUTTON_X, GLFW_GAMEPAD_BUTTON_B};
    for (size_t i = 0; i < 3; ++i) {
        crystals::GamepadButtonsDown down{};
        GLFWgamepadstate pad = releasedPad();
        pad.buttons[buttons[i]] = GLFW_PRESS;
        crystals::GamepadSample sample;
        crystals::addGamepadState(pad.buttons, pad.axes, down, sample);
        for (size_t k = 0; k < 3; ++k) EXPECT_EQ(sample.buttons[k], k == i) << i << ", " << k;
        EXPECT_FALSE(sample.toggleOverlay);
    }
}

TEST(Gamepad, SticksMoveAndTurnPastTheDeadZone) {
    crystals::GamepadButtonsDown down{};
    GLFWgamepadstate pad = releasedPad();
    pad.axes[GLFW_GAMEPAD_AXIS_LEFT_Y] = -1.0f;    // pushed up: forward
    pad.axes[GLFW_GAMEPAD_AXIS_LEFT_X] = 0.2f;     // inside the dead zone
    pad.axes[GLFW_GAMEPAD_AXIS_RIGHT_X] = 0.625f;  // half way past the zone, to the right
    pad.axes[GLFW_GAMEPAD_AXIS_RIGHT_Y] = 1.0f;    // pulled down: looks down
    crystals::GamepadSample sample;
    crystals::addGamepadState(pad.buttons, pad.axes, down, sample);
    EXPECT_FLOAT_EQ(sample.move.forward, 1.0f);
    EXPECT_FLOAT_EQ(sample.move.right, 0.0f);
    EXPECT_FLOAT_EQ(sample.turn.x, -0.5f);  // right turns right: negative yaw
    EXPECT_FLOAT_EQ(sample.turn.y, -1.0f);
}

}  // namespace
