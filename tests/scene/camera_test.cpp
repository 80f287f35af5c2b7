// The camera: view matrices, moves refused outside the radius-9 sphere, turns that keep the
// direction away from the vertical.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

#include "scene/camera.hpp"

namespace crystals {
namespace {

void expectNear(glm::vec3 a, glm::vec3 b, float eps = 1e-5f) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], eps) << "component " << i;
}

TEST(Camera, ViewMapsEyeToOriginAndDirectionToMinusZ) {
    const Camera camera;  // the original's start
    const glm::mat4 view = viewMatrix(camera);
    expectNear(glm::vec3(view * glm::vec4(camera.position, 1.0f)), glm::vec3(0.0f));
    expectNear(glm::vec3(view * glm::vec4(glm::normalize(camera.direction), 0.0f)),
               glm::vec3(0, 0, -1));
    // Up stays in the upper half of the view.
    EXPECT_GT((view * glm::vec4(0, 1, 0, 0)).y, 0.0f);
}

TEST(Camera, DirectionNeedNotBeNormalised) {
    Camera a, b;
    b.direction *= 3.0f;
    const glm::mat4 va = viewMatrix(a), vb = viewMatrix(b);
    for (int c = 0; c < 4; ++c) expectNear(glm::vec3(va[c]), glm::vec3(vb[c]));
}

TEST(Camera, RotationOnlyViewDropsTranslation) {
    const Camera camera;
    const glm::mat4 view = viewMatrix(camera);
    const glm::mat4 rot = rotationOnlyView(camera);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(glm::vec3(rot[c]), glm::vec3(view[c]));
    EXPECT_EQ(rot[3], glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(rot[0][3], 0.0f);
    EXPECT_EQ(rot[1][3], 0.0f);
    EXPECT_EQ(rot[2][3], 0.0f);
}

TEST(Camera, MovesForwardAndSideways) {
    Camera camera;
    camera.position = {0, 0, 0};
    camera.direction = {0, 0, -2};
    EXPECT_TRUE(moveCamera(camera, 1.0f, 0.0f));
    expectNear(camera.position, {0, 0, -1});
    EXPECT_TRUE(moveCamera(camera, 0.0f, 0.5f));  // right of -Z with +Y up is +X
    expectNear(camera.position, {0.5f, 0, -1});
    EXPECT_TRUE(moveCamera(camera, -1.0f, -0.5f));
    expectNear(camera.position, {0, 0, 0});
}

TEST(Camera, MoveRefusedOutsideRadiusNine) {
    Camera camera;
    camera.position = {0, 0, 8.5f};
    camera.direction = {0, 0, 1};
    EXPECT_TRUE(moveCamera(camera, 0.5f, 0.0f));  // exactly on the sphere is allowed
    expectNear(camera.position, {0, 0, 9.0f});
    const Camera before = camera;
    EXPECT_FALSE(moveCamera(camera, 0.1f, 0.0f));
    EXPECT_EQ(camera.position, before.position);
    EXPECT_EQ(camera.direction, before.direction);
    EXPECT_FALSE(moveCamera(camera, 0.0f, 5.0f));  // sideways out too
    EXPECT_EQ(camera.position, before.position);
    EXPECT_TRUE(moveCamera(camera, -0.1f, 0.0f));  // back inside
}

TEST(Camera, YawTurnsAboutWorldUp) {
    Camera camera;
    camera.direction = {0, 0, -1};
    turnCamera(camera, glm::half_pi<float>(), 0.0f);
    expectNear(glm::normalize(camera.direction), {-1, 0, 0});  // counter-clockwise seen from +Y
    turnCamera(camera, -glm::half_pi<float>(), 0.0f);
    expectNear(glm::normalize(camera.direction), {0, 0, -1});
}

TEST(Camera, PitchRaisesTheView) {
    Camera camera;
    camera.direction = {0, 0, -1};
    turnCamera(camera, 0.0f, glm::radians(30.0f));
    const glm::vec3 d = glm::normalize(camera.direction);
    EXPECT_NEAR(d.y, std::sin(glm::radians(30.0f)), 1e-5f);
    EXPECT_NEAR(d.x, 0.0f, 1e-6f);
    EXPECT_LT(d.z, 0.0f);
}

TEST(Camera, PitchClampedShortOfVertical) {
    for (const float pitch : {10.0f, -10.0f}) {
        Camera camera;
        for (int i = 0; i < 10; ++i) turnCamera(camera, 0.1f, pitch);
        const glm::vec3 d = glm::normalize(camera.direction);
        const float elevation = glm::degrees(std::asin(d.y));
        EXPECT_NEAR(std::abs(elevation), 89.0f, 1e-3f);
        EXPECT_LT(std::abs(glm::dot(d, camera.up)), 1.0f);
        const glm::mat4 view = viewMatrix(camera);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(view[c][r]));
    }
}

TEST(Camera, TurnKeepsPositionAndElevationOnYaw) {
    Camera camera;
    const glm::vec3 position = camera.position;
    const float before = glm::normalize(camera.direction).y;
    turnCamera(camera, 1.0f, 0.0f);
    EXPECT_EQ(camera.position, position);
    EXPECT_NEAR(glm::normalize(camera.direction).y, before, 1e-5f);
}

}  // namespace
// The view's rotation: finite rows, unit length, perpendicular, right-handed; the direction
// maps to -Z.
void expectOrthonormalView(const Camera& camera) {
    const glm::mat4 view = viewMatrix(camera);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) ASSERT_TRUE(std::isfinite(view[c][r])) << c << "," << r;
    const glm::mat3 m(view);
    const glm::mat3 product = glm::transpose(m) * m;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(product[c][r], c == r ? 1.0f : 0.0f, 1e-5f);
    EXPECT_NEAR(glm::determinant(m), 1.0f, 1e-5f);
    const glm::vec3 d = camera.direction;
    const float largest = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    expectNear(m * glm::normalize(d / largest), glm::vec3(0, 0, -1), 1e-4f);
}

TEST(Camera, LooksStraightUpAndDown) {
    for (const glm::vec3 direction :
         {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(0, -5, 0), glm::vec3(1e-7f, 1, 0),
          glm::vec3(0, -1, 1e-6f), glm::vec3(3e-4f, -1, -2e-4f)}) {
        Camera camera;
        camera.direction = direction;
        SCOPED_TRACE(testing::Message() << direction.x << "," << direction.y << "," << direction.z);
        expectOrthonormalView(camera);
        Camera moved = camera;
        EXPECT_TRUE(moveCamera(moved, 0.0f, 0.5f));
        for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(moved.position[i]));
    }
}

TEST(Camera, TinyDirectionsNormalise) {
    for (const glm::vec3 direction :
         {glm::vec3(1e-30f, 0, 0), glm::vec3(0, -1e-25f, 0), glm::vec3(1e-20f, 2e-20f, -1e-20f)}) {
        Camera camera;
        camera.direction = direction;
        SCOPED_TRACE(testing::Message() << direction.x << "," << direction.y << "," << direction.z);
        expectOrthonormalView(camera);
    }
}

}  // namespace crystals
