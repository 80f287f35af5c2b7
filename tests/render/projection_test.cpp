// The GL-to-Vulkan conventions: the projection maps near to depth 0 and far to 1, and keeps
// GL's clip-space Y (up is +Y), so that the unflipped viewport yields GL's row order.
#include <gtest/gtest.h>

#include "render/gl_conventions.hpp"
#include "scene/camera.hpp"

namespace {

float depthAt(const glm::mat4& p, float distance) {
    glm::vec4 clip = p * glm::vec4(0.0f, 0.0f, -distance, 1.0f);
    return clip.z / clip.w;
}

TEST(Projection, NearMapsToZeroFarToOne) {
    const glm::mat4 p = crystals::gl::projection(glm::radians(58.3f), 16.0f / 9.0f, crystals::kNear,
                                                 crystals::kFar);
    EXPECT_NEAR(depthAt(p, crystals::kNear), 0.0f, 1e-6f);
    EXPECT_NEAR(depthAt(p, crystals::kFar), 1.0f, 1e-6f);
    EXPECT_GT(depthAt(p, 1.0f), 0.0f);
    EXPECT_LT(depthAt(p, 1.0f), 1.0f);
}

TEST(Projection, KeepsGlClipSpaceYUp) {
    const glm::mat4 p = crystals::gl::projection(glm::radians(45.0f), 1.0f, 0.1f, 10.0f);
    glm::vec4 above = p * glm::vec4(0.0f, 1.0f, -2.0f, 1.0f);
    EXPECT_GT(above.y / above.w, 0.0f);
    // tan(fov/2) = 1/p[1][1], as in GL.
    EXPECT_NEAR(1.0f / p[1][1], std::tan(glm::radians(22.5f)), 1e-6f);
}

TEST(Projection, ViewportIsNotFlipped) {
    VkViewport v = crystals::gl::viewport({320, 180});
    EXPECT_GT(v.height, 0.0f);
    EXPECT_EQ(v.y, 0.0f);
    EXPECT_EQ(crystals::gl::kFrontFace, VK_FRONT_FACE_CLOCKWISE);
}

}  // namespace
