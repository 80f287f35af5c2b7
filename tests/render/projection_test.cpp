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

// Where Vulkan's viewport transform puts an NDC point (the spec's "Controlling the Viewport":
// x_f = x + width / 2 * (x_d + 1), likewise y).
glm::vec2 framebufferPoint(const VkViewport& v, glm::vec2 ndc) {
    return {v.x + v.width / 2.0f * (ndc.x + 1.0f), v.y + v.height / 2.0f * (ndc.y + 1.0f)};
}

// Vulkan's signed area of a triangle in framebuffer coordinates (the spec's "Basic Polygon
// Rasterization": a = -1/2 * sum of x_i * y_i+1 - x_i+1 * y_i). VK_FRONT_FACE_COUNTER_CLOCKWISE
// takes a positive area as front-facing, VK_FRONT_FACE_CLOCKWISE a negative one.
float vulkanArea(const VkViewport& v, const glm::vec2 (&ndc)[3]) {
    float sum = 0.0f;
    for (int i = 0; i < 3; ++i) {
        const glm::vec2 p = framebufferPoint(v, ndc[i]), q = framebufferPoint(v, ndc[(i + 1) % 3]);
        sum += p.x * q.y - q.x * p.y;
    }
    return -0.5f * sum;
}

TEST(Projection, ViewportKeepsGlRowOrder) {
    const VkViewport v = crystals::gl::viewport({320, 180});
    // The whole target, NDC y = -1 on row 0: GL's bottom row, as the images are bottom-up.
    EXPECT_EQ(framebufferPoint(v, {-1.0f, -1.0f}), glm::vec2(0.0f, 0.0f));
    EXPECT_EQ(framebufferPoint(v, {1.0f, 1.0f}), glm::vec2(320.0f, 180.0f));
    EXPECT_TRUE(crystals::gl::kImagesBottomUp);
    // Depth as the projection makes it: near at 0, far at 1.
    EXPECT_EQ(v.minDepth, 0.0f);
    EXPECT_EQ(v.maxDepth, 1.0f);
}

TEST(Projection, GlFrontFacesAreFrontInVulkan) {
    // Counter-clockwise with y up: a GL front face. Through the viewport, under kFrontFace.
    const glm::vec2 glFront[3] = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.0f, 0.5f}};
    const float area = vulkanArea(crystals::gl::viewport({320, 180}), glFront);
    ASSERT_NE(area, 0.0f);
    const bool front =
        crystals::gl::kFrontFace == VK_FRONT_FACE_COUNTER_CLOCKWISE ? area > 0.0f : area < 0.0f;
    EXPECT_TRUE(front) << "Vulkan area " << area;
}

TEST(Projection, PostViewportGivesGlWindowDepth) {
    // GL maps NDC z in [-1, 1] to 0.5 * z + 0.5; the full-screen pass's z = 0 reads 0.5.
    const VkViewport v = crystals::gl::postViewport({64, 32});
    EXPECT_EQ(framebufferPoint(v, {-1.0f, -1.0f}), glm::vec2(0.0f, 0.0f));
    EXPECT_EQ(framebufferPoint(v, {1.0f, 1.0f}), glm::vec2(64.0f, 32.0f));
    EXPECT_EQ(v.minDepth + (v.maxDepth - v.minDepth) * 0.0f, 0.5f);
    EXPECT_EQ(v.minDepth + (v.maxDepth - v.minDepth) * 1.0f, 1.0f);
}

}  // namespace
