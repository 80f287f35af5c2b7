// The input mapping, without a window: what each key does, the --script key names, the dead
// zone, held keys and the drag turn (a full window width or height is 45 degrees).
#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/script_keys.hpp"
#include "window/input.hpp"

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

}  // namespace
