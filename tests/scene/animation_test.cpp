// The three animations: their limits at the right times, the exact rest pose at and after the
// end, and triggers ignored while running.
#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include "scene/animation.hpp"

namespace crystals {
namespace {

void expectRest(const Pose& pose) {
    EXPECT_EQ(pose.translation, glm::vec3(0.0f));
    EXPECT_EQ(pose.rotation, glm::vec3(0.0f));
    EXPECT_EQ(pose.scale, glm::vec3(1.0f));
}

AnimationState startedAt(double start) {
    return AnimationState{start};
}

TEST(Animation, Durations) {
    EXPECT_DOUBLE_EQ(animationDuration(AnimationKind::Translate), 1.0);
    EXPECT_DOUBLE_EQ(animationDuration(AnimationKind::Scale), 2.0);
    EXPECT_DOUBLE_EQ(animationDuration(AnimationKind::Rotate), 1.0);
}

TEST(Animation, NeverTriggeredIsAtRest) {
    const AnimationState state;
    for (const auto kind :
         {AnimationKind::Translate, AnimationKind::Scale, AnimationKind::Rotate}) {
        EXPECT_FALSE(isRunning(state, kind, 0.0));
        expectRest(poseAt(kind, state, 0.0));
        expectRest(poseAt(kind, state, 100.0));
    }
}

TEST(Animation, EmeraldRisesToOneThenFalls) {
    const auto state = startedAt(10.0);
    const auto kind = AnimationKind::Translate;
    EXPECT_FLOAT_EQ(poseAt(kind, state, 10.25).translation.y, 0.5f);  // 2 units/s
    EXPECT_FLOAT_EQ(poseAt(kind, state, 10.5).translation.y, 1.0f);   // the top
    EXPECT_FLOAT_EQ(poseAt(kind, state, 10.75).translation.y, 0.5f);
    EXPECT_EQ(poseAt(kind, state, 10.5).translation.x, 0.0f);
    EXPECT_EQ(poseAt(kind, state, 10.5).translation.z, 0.0f);
    EXPECT_EQ(poseAt(kind, state, 10.5).scale, glm::vec3(1.0f));
    for (double t = 10.0; t < 11.0; t += 0.01) {
        const float y = poseAt(kind, state, t).translation.y;
        EXPECT_GE(y, 0.0f);
        EXPECT_LE(y, 1.0f);
    }
}

TEST(Animation, PolyhedronShrinksToZeroAndGrowsBack) {
    const auto state = startedAt(0.0);
    const auto kind = AnimationKind::Scale;
    EXPECT_FLOAT_EQ(poseAt(kind, state, 0.5).scale.x, 0.5f);
    EXPECT_EQ(poseAt(kind, state, 1.0).scale, glm::vec3(0.0f));
    EXPECT_FLOAT_EQ(poseAt(kind, state, 1.5).scale.y, 0.5f);
    const Pose p = poseAt(kind, state, 0.3);
    EXPECT_EQ(p.scale.x, p.scale.y);  // uniform
    EXPECT_EQ(p.scale.y, p.scale.z);
    EXPECT_EQ(p.translation, glm::vec3(0.0f));
}

TEST(Animation, TorusTurnsOnceAboutY) {
    const auto state = startedAt(2.0);
    const auto kind = AnimationKind::Rotate;
    const Pose quarter = poseAt(kind, state, 2.25);
    EXPECT_FLOAT_EQ(quarter.rotation.y, glm::half_pi<float>());
    EXPECT_EQ(quarter.rotation.x, 0.0f);
    EXPECT_EQ(quarter.rotation.z, 0.0f);
    EXPECT_FLOAT_EQ(poseAt(kind, state, 2.5).rotation.y, glm::pi<float>());
    EXPECT_NEAR(poseAt(kind, state, 2.999).rotation.y, glm::two_pi<float>(), 1e-2);
}

TEST(Animation, RestPoseExactlyAtAndAfterTheEndAndBeforeTheStart) {
    for (const auto kind :
         {AnimationKind::Translate, AnimationKind::Scale, AnimationKind::Rotate}) {
        const auto state = startedAt(5.0);
        const double end = 5.0 + animationDuration(kind);
        expectRest(poseAt(kind, state, 4.0));
        expectRest(poseAt(kind, state, end));
        expectRest(poseAt(kind, state, end + 0.001));
        expectRest(poseAt(kind, state, end + 1000.0));
        EXPECT_TRUE(isRunning(state, kind, 5.0));
        EXPECT_TRUE(isRunning(state, kind, end - 1e-6));
        EXPECT_FALSE(isRunning(state, kind, end));
    }
}

TEST(Animation, RetriggerIgnoredWhileRunningAllowedAfter) {
    for (const auto kind :
         {AnimationKind::Translate, AnimationKind::Scale, AnimationKind::Rotate}) {
        AnimationState state;
        EXPECT_TRUE(trigger(state, kind, 1.0));
        EXPECT_FALSE(trigger(state, kind, 1.2));
        EXPECT_EQ(*state.start, 1.0);  // unchanged
        const double end = 1.0 + animationDuration(kind);
        EXPECT_FALSE(trigger(state, kind, end - 0.01));
        EXPECT_TRUE(trigger(state, kind, end));
        EXPECT_EQ(*state.start, end);
        EXPECT_TRUE(isRunning(state, kind, end + 0.01));
    }
}

TEST(Animation, IndependentStates) {
    AnimationState a, b;
    EXPECT_TRUE(trigger(a, AnimationKind::Translate, 0.0));
    EXPECT_TRUE(trigger(b, AnimationKind::Rotate, 0.1));
    EXPECT_TRUE(isRunning(a, AnimationKind::Translate, 0.2));
    EXPECT_TRUE(isRunning(b, AnimationKind::Rotate, 0.2));
}

}  // namespace
}  // namespace crystals
