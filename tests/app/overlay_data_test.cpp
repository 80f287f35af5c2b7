// The overlay's data source (app/overlay/overlay_data): the matrices it shows are those of the
// FrameState the frame is recorded with (makeFrameState, what headless and the window hand
// the renderer), its parameters are the animations' values, and the highlighted entries are
// exactly the ones the running transformation moves.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "app/overlay/overlay_data.hpp"
#include "scene/animation.hpp"

namespace crystals {
namespace {

constexpr double kNow = 0.25;  // a quarter into every animation
constexpr float kFov = 50.0f;

struct Shown {
    SceneState scene;
    FrameState frame;  // what the renderer records with
    FrameState rest;   // the same frame with nothing animating
    OverlayData data;
};

Shown showAllAnimating() {
    Shown s;
    s.rest = makeFrameState(s.scene, kNow, 15, 800, 450, kFov);
    for (size_t i = 0; i < kCrystals.size(); ++i) EXPECT_TRUE(triggerCrystal(s.scene, i, 0.0));
    s.frame = makeFrameState(s.scene, kNow, 15, 800, 450, kFov);
    describeScene(s.data, s.scene, s.frame, kFov);
    return s;
}

TEST(OverlayData, MatricesAreTheOnesTheFrameIsRecordedWith) {
    const Shown s = showAllAnimating();
    for (size_t i = 0; i < kCrystals.size(); ++i) {
        EXPECT_EQ(s.data.crystals[i].model, s.frame.models[i]) << kCrystals[i].name;
        EXPECT_EQ(s.data.crystals[i].normalMatrix, normalMatrix(s.frame.models[i]));
        EXPECT_TRUE(s.data.crystals[i].animating);
    }
    EXPECT_EQ(s.data.camera.view, s.frame.view);
    EXPECT_EQ(s.data.camera.projection, s.frame.projection);
    EXPECT_EQ(s.data.camera.position, s.frame.eye);
    EXPECT_FLOAT_EQ(s.data.camera.fovDegrees, kFov);
    EXPECT_NEAR(glm::length(s.data.camera.direction), 1.0f, 1e-6f);
}

TEST(OverlayData, ParametersAndMatricesFollowTheAnimations) {
    const Shown s = showAllAnimating();
    // Emerald: up at 2 units/s, so 0.5 high; its matrix translates to its base plus that.
    const CrystalPanel& emerald = s.data.crystals[0];
    EXPECT_EQ(emerald.parameter, "height");
    EXPECT_NEAR(emerald.value, 0.5f, 1e-5f);
    EXPECT_NEAR(emerald.model[3][1], kCrystals[0].position.y + 0.5f, 1e-5f);
    // Polyhedron: 1 -> 0 over its first second, so 0.75; the diagonal and its normal matrix.
    const CrystalPanel& polyhedron = s.data.crystals[1];
    EXPECT_NEAR(polyhedron.value, 0.75f, 1e-5f);
    EXPECT_NEAR(polyhedron.model[1][1], 0.75f, 1e-5f);
    EXPECT_NEAR(polyhedron.normalMatrix[1][1], 1.0f / 0.75f, 1e-4f);
    // Torus knot: a turn a second, so 90 degrees: the x axis goes to -z.
    const CrystalPanel& torus = s.data.crystals[2];
    EXPECT_NEAR(torus.value, 90.0f, 1e-3f);
    EXPECT_NEAR(torus.model[0][2], -1.0f, 1e-5f);
    EXPECT_NEAR(torus.model[0][0], 0.0f, 1e-5f);
}

TEST(OverlayData, HighlightedEntriesAreExactlyTheMovedOnes) {
    const Shown s = showAllAnimating();
    for (size_t i = 0; i < kCrystals.size(); ++i) {
        const CrystalPanel& c = s.data.crystals[i];
        int highlighted = 0;
        for (int column = 0; column < 4; ++column)
            for (int row = 0; row < 4; ++row) {
                const bool moved =
                    std::abs(c.model[column][row] - s.rest.models[i][column][row]) > 1e-4f;
                EXPECT_EQ(c.changes[size_t(column)][size_t(row)], moved)
                    << kCrystals[i].name << " [" << column << "][" << row << "]";
                highlighted += c.changes[size_t(column)][size_t(row)];
            }
        EXPECT_GT(highlighted, 0) << kCrystals[i].name;
    }
}

TEST(OverlayData, AtRestNothingAnimates) {
    SceneState scene;
    const FrameState frame = makeFrameState(scene, 3.0, 180, 800, 450, kFov);
    OverlayData data;
    describeScene(data, scene, frame, kFov);
    EXPECT_FALSE(data.crystals[0].animating);
    EXPECT_FLOAT_EQ(data.crystals[0].value, 0.0f);
    EXPECT_FLOAT_EQ(data.crystals[1].value, 1.0f);
    EXPECT_EQ(data.crystals[1].model, frame.models[1]);
}

TEST(FrameHistory, KeepsTheLast240IntervalsOldestFirst) {
    FrameHistory history;
    FramePanel panel;
    history.describe(panel);
    EXPECT_TRUE(panel.history.empty());
    EXPECT_EQ(panel.framesPerSecond, 0.0f);
    for (int k = 1; k <= 300; ++k) history.add(float(k));
    history.describe(panel);
    ASSERT_EQ(panel.history.size(), kFrameHistory);
    EXPECT_EQ(panel.history.front(), 61.0f);
    EXPECT_EQ(panel.history.back(), 300.0f);
    EXPECT_EQ(panel.frameMs, 300.0f);
    // 240 frames in sum(61..300) ms.
    EXPECT_NEAR(panel.framesPerSecond, 1000.0f * 240.0f / (240.0f * (61.0f + 300.0f) / 2.0f),
                1e-3f);
}

}  // namespace
}  // namespace crystals
