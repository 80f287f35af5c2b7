// The scene's state over time: the fixed clock, the crystals' keys, and the FrameState each
// frame gets (its camera, projection and each crystal's model matrix at that time).
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/constants.hpp>

#include "app/shared/simulation.hpp"

namespace crystals {
namespace {

constexpr size_t kEmerald = 0, kPolyhedron = 1, kTorusKnot = 2;  // kCrystals order

// Where the model matrix puts the point `p` of the mesh.
glm::vec3 place(const glm::mat4& model, glm::vec3 p) {
    return glm::vec3(model * glm::vec4(p, 1.0f));
}

void expectNear(glm::vec3 got, glm::vec3 want) {
    EXPECT_NEAR(got.x, want.x, 1e-5f);
    EXPECT_NEAR(got.y, want.y, 1e-5f);
    EXPECT_NEAR(got.z, want.z, 1e-5f);
}

TEST(Simulation, FixedClockIsSixtyFramesASecond) {
    EXPECT_EQ(fixedFrameTime(0), 0.0);
    EXPECT_EQ(fixedFrameTime(30), 0.5);
    EXPECT_EQ(fixedFrameTime(60), 1.0);
    EXPECT_EQ(fixedFrameTime(6000), 100.0);
}

TEST(Simulation, EachKeyStartsItsCrystalOnceWhileItRuns) {
    SceneState scene;
    EXPECT_TRUE(pressKey(scene, 'f', 1.0));  // either case
    EXPECT_EQ(scene.animations[kEmerald].start, 1.0);
    EXPECT_FALSE(scene.animations[kPolyhedron].start.has_value());
    EXPECT_FALSE(scene.animations[kTorusKnot].start.has_value());
    EXPECT_FALSE(pressKey(scene, 'F', 1.5));  // still running (1 s)
    EXPECT_EQ(scene.animations[kEmerald].start, 1.0);
    EXPECT_TRUE(pressKey(scene, 'F', 2.0));  // finished
    EXPECT_EQ(scene.animations[kEmerald].start, 2.0);
    EXPECT_TRUE(pressKey(scene, 'G', 2.0));
    EXPECT_EQ(scene.animations[kPolyhedron].start, 2.0);
    EXPECT_TRUE(pressKey(scene, 'h', 3.0));
    EXPECT_EQ(scene.animations[kTorusKnot].start, 3.0);
    for (char other : {'A', 'x', ' ', '1', '\0'}) EXPECT_FALSE(pressKey(scene, other, 9.0));
}

TEST(Simulation, TriggerCrystalStartsTheOneGiven) {
    SceneState scene;
    EXPECT_TRUE(triggerCrystal(scene, kTorusKnot, 0.25));
    EXPECT_EQ(scene.animations[kTorusKnot].start, 0.25);
    EXPECT_FALSE(scene.animations[kEmerald].start.has_value());
    EXPECT_FALSE(triggerCrystal(scene, kTorusKnot, 0.5));
}

TEST(Simulation, FrameStateCarriesTheClockTheTargetAndTheCamera) {
    SceneState scene;
    scene.camera.position = {1.0f, 2.0f, 3.0f};
    const FrameState s = makeFrameState(scene, 1.25, 75, 640, 360, 60.0f);
    EXPECT_EQ(s.time, 1.25);
    EXPECT_EQ(s.frame, 75u);
    EXPECT_EQ(s.resolution, glm::uvec2(640, 360));
    EXPECT_EQ(s.eye, scene.camera.position);
    // The view puts the camera at the origin; the sky's view keeps only the rotation.
    expectNear(place(s.view, scene.camera.position), glm::vec3(0.0f));
    expectNear(place(s.skyView, glm::vec3(0.0f)), glm::vec3(0.0f));
    expectNear(glm::vec3(s.skyView * glm::vec4(1, 0, 0, 0)),
               glm::vec3(s.view * glm::vec4(1, 0, 0, 0)));
    // The projection's vertical field of view and the target's aspect ratio.
    EXPECT_NEAR(s.projection[1][1], 1.0f / std::tan(glm::radians(30.0f)), 1e-5f);
    EXPECT_NEAR(s.projection[1][1] / s.projection[0][0], 640.0f / 360.0f, 1e-5f);
}

TEST(Simulation, ModelsAtRestSitAtTheCrystalsPositions) {
    const FrameState s = makeFrameState(SceneState{}, 0.5, 30, 100, 100, kDefaultFovDegrees);
    for (size_t i = 0; i < kCrystals.size(); ++i) {
        expectNear(place(s.models[i], glm::vec3(0.0f)), kCrystals[i].position);
        expectNear(place(s.models[i], glm::vec3(1.0f, 1.0f, 1.0f)),
                   kCrystals[i].position + glm::vec3(1.0f));
    }
}

TEST(Simulation, EachModelFollowsItsOwnCrystalsAnimation) {
    SceneState scene;
    triggerCrystal(scene, kEmerald, 0.125);   // up 2 units/s for 0.5 s
    triggerCrystal(scene, kPolyhedron, 0.0);  // scale 1 -> 0 over 1 s
    triggerCrystal(scene, kTorusKnot, 0.0);   // one turn about +Y in 1 s
    const FrameState s = makeFrameState(scene, 0.25, 15, 100, 100, kDefaultFovDegrees);
    const glm::vec3 emerald = kCrystals[kEmerald].position;
    const glm::vec3 polyhedron = kCrystals[kPolyhedron].position;
    const glm::vec3 torus = kCrystals[kTorusKnot].position;
    // The emerald 0.125 s in, the others 0.25 s in.
    expectNear(place(s.models[kEmerald], glm::vec3(0.0f)), emerald + glm::vec3(0, 0.25f, 0));
    expectNear(place(s.models[kEmerald], glm::vec3(1, 0, 0)), emerald + glm::vec3(1, 0.25f, 0));
    expectNear(place(s.models[kPolyhedron], glm::vec3(1, 1, 1)), polyhedron + glm::vec3(0.75f));
    // A quarter turn about +Y (right-handed): +X goes to -Z.
    expectNear(place(s.models[kTorusKnot], glm::vec3(1, 0, 0)), torus + glm::vec3(0, 0, -1));
    // Once over, every crystal is back at rest.
    const FrameState later = makeFrameState(scene, 2.0, 120, 100, 100, kDefaultFovDegrees);
    for (size_t i = 0; i < kCrystals.size(); ++i)
        expectNear(place(later.models[i], glm::vec3(1, 0, 0)),
                   kCrystals[i].position + glm::vec3(1, 0, 0));
}

}  // namespace
}  // namespace crystals
