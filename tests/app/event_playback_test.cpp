// --events played back: each key pressed once, at the time given or at its own frame's time.
#include <gtest/gtest.h>

#include <vector>

#include "app/shared/event_playback.hpp"

namespace crystals {
namespace {

constexpr size_t kEmerald = 0, kPolyhedron = 1, kTorusKnot = 2;  // keys F, G, H

TEST(EventPlayback, PressesEachFramesKeysOnceWhenItIsReached) {
    const std::vector<KeyEvent> events{{'F', 0}, {'G', 12}, {'H', 12}, {'F', 90}};
    EventPlayback playback(events);
    SceneState scene;
    playback.pressThrough(0, scene, 0.0);
    EXPECT_EQ(scene.animations[kEmerald].start, 0.0);
    EXPECT_FALSE(scene.animations[kPolyhedron].start.has_value());
    playback.pressThrough(11, scene, 0.18);
    EXPECT_FALSE(scene.animations[kPolyhedron].start.has_value());
    playback.pressThrough(12, scene, 0.2);
    EXPECT_EQ(scene.animations[kPolyhedron].start, 0.2);
    EXPECT_EQ(scene.animations[kTorusKnot].start, 0.2);
    // Frame 12 again, after every animation ended: nothing is pressed twice.
    playback.pressThrough(12, scene, 5.0);
    EXPECT_EQ(scene.animations[kEmerald].start, 0.0);
    EXPECT_EQ(scene.animations[kPolyhedron].start, 0.2);
    // A frame skipped over still has its keys pressed, at the time of the frame reached.
    playback.pressThrough(200, scene, 6.0);
    EXPECT_EQ(scene.animations[kEmerald].start, 6.0);
}

TEST(EventPlayback, PressBeforeReplaysEarlierFramesAtTheirOwnTimes) {
    // --first-frame 100: the scene must be that of a run from frame 0.
    const std::vector<KeyEvent> events{{'F', 30}, {'G', 60}, {'F', 90}, {'H', 100}};
    EventPlayback playback(events);
    SceneState scene;
    playback.pressBefore(100, scene, fixedFrameTime);
    EXPECT_EQ(scene.animations[kEmerald].start, 1.5);  // frame 90, the first press (0.5 s) over
    EXPECT_EQ(scene.animations[kPolyhedron].start, 1.0);
    EXPECT_FALSE(scene.animations[kTorusKnot].start.has_value());  // frame 100 is not before 100
    playback.pressThrough(100, scene, fixedFrameTime(100));
    EXPECT_EQ(scene.animations[kTorusKnot].start, fixedFrameTime(100));
}

TEST(EventPlayback, NoEventsPressNothing) {
    EventPlayback playback({});
    SceneState scene;
    playback.pressBefore(50, scene, fixedFrameTime);
    playback.pressThrough(100, scene, 1.0);
    for (const AnimationState& a : scene.animations) EXPECT_FALSE(a.start.has_value());
}

}  // namespace
}  // namespace crystals
