// The report's matrices: each written out from its element formulas, their action on the axes,
// and the model matrix as the product T * Rx * Ry * Rz * S.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "scene/animation.hpp"

namespace crystals {
namespace {

// A matrix from its rows as printed in the report (glm stores columns).
glm::mat4 fromRows(const float r[4][4]) {
    glm::mat4 m;
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) m[col][row] = r[row][col];
    return m;
}

void expectNear(const glm::mat4& a, const glm::mat4& b, float eps = 1e-6f) {
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row)
            EXPECT_NEAR(a[col][row], b[col][row], eps) << "row " << row << ", column " << col;
}

void expectNear(glm::vec4 a, glm::vec4 b, float eps = 1e-6f) {
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], b[i], eps) << "component " << i;
}

glm::mat4 reportT(float x, float y, float z) {
    const float r[4][4] = {{1, 0, 0, x}, {0, 1, 0, y}, {0, 0, 1, z}, {0, 0, 0, 1}};
    return fromRows(r);
}
glm::mat4 reportS(float x, float y, float z) {
    const float r[4][4] = {{x, 0, 0, 0}, {0, y, 0, 0}, {0, 0, z, 0}, {0, 0, 0, 1}};
    return fromRows(r);
}
glm::mat4 reportRx(float a) {
    const float c = std::cos(a), s = std::sin(a);
    const float r[4][4] = {{1, 0, 0, 0}, {0, c, -s, 0}, {0, s, c, 0}, {0, 0, 0, 1}};
    return fromRows(r);
}
glm::mat4 reportRy(float a) {
    const float c = std::cos(a), s = std::sin(a);
    const float r[4][4] = {{c, 0, s, 0}, {0, 1, 0, 0}, {-s, 0, c, 0}, {0, 0, 0, 1}};
    return fromRows(r);
}
// The report repeats the X pattern for Z (a typo); this is the rotation about Z.
glm::mat4 reportRz(float a) {
    const float c = std::cos(a), s = std::sin(a);
    const float r[4][4] = {{c, -s, 0, 0}, {s, c, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    return fromRows(r);
}

TEST(Matrices, ElementFormulas) {
    for (const float a : {0.0f, 0.3f, -1.2f, 2.5f, glm::pi<float>()}) {
        expectNear(rotationX(a), reportRx(a));
        expectNear(rotationY(a), reportRy(a));
        expectNear(rotationZ(a), reportRz(a));
    }
    EXPECT_EQ(translationMatrix({1, 2, 3}), reportT(1, 2, 3));
    EXPECT_EQ(scaleMatrix({2, 3, 4}), reportS(2, 3, 4));
    // Element by element, with glm's [column][row] indexing.
    const glm::mat4 rx = rotationX(0.5f);
    EXPECT_FLOAT_EQ(rx[1][1], std::cos(0.5f));
    EXPECT_FLOAT_EQ(rx[2][1], -std::sin(0.5f));
    EXPECT_FLOAT_EQ(rx[1][2], std::sin(0.5f));
    EXPECT_EQ(translationMatrix({7, 8, 9})[3], glm::vec4(7, 8, 9, 1));
}

TEST(Matrices, AxisActions) {
    const float q = glm::half_pi<float>();
    expectNear(rotationX(q) * glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0));  // +Y -> +Z
    expectNear(rotationY(q) * glm::vec4(0, 0, 1, 0), glm::vec4(1, 0, 0, 0));  // +Z -> +X
    expectNear(rotationZ(q) * glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0));  // +X -> +Y
    expectNear(translationMatrix({1, 2, 3}) * glm::vec4(1, 1, 1, 1), glm::vec4(2, 3, 4, 1));
    expectNear(translationMatrix({1, 2, 3}) * glm::vec4(1, 1, 1, 0), glm::vec4(1, 1, 1, 0));
    expectNear(scaleMatrix({2, 3, 4}) * glm::vec4(1, 1, 1, 1), glm::vec4(2, 3, 4, 1));
}

TEST(Matrices, AgreeWithGlm) {
    const glm::mat4 id(1.0f);
    expectNear(rotationX(0.7f), glm::rotate(id, 0.7f, glm::vec3(1, 0, 0)));
    expectNear(rotationY(0.7f), glm::rotate(id, 0.7f, glm::vec3(0, 1, 0)));
    expectNear(rotationZ(0.7f), glm::rotate(id, 0.7f, glm::vec3(0, 0, 1)));
    expectNear(translationMatrix({1, -2, 3}), glm::translate(id, glm::vec3(1, -2, 3)));
    expectNear(scaleMatrix({2, 1, 0.5f}), glm::scale(id, glm::vec3(2, 1, 0.5f)));
}

TEST(Matrices, ModelMatrixIsTRxRyRzS) {
    Pose pose;
    pose.translation = {0.1f, 0.9f, -0.3f};
    pose.rotation = {0.4f, 1.3f, -0.6f};
    pose.scale = {0.5f, 2.0f, 1.5f};
    const glm::vec3 base(1, 0, -1);
    const glm::mat4 expected = reportT(1.1f, 0.9f, -1.3f) * reportRx(0.4f) * reportRy(1.3f) *
                               reportRz(-0.6f) * reportS(0.5f, 2.0f, 1.5f);
    expectNear(modelMatrix(base, pose), expected, 1e-5f);
    // Scale first, then rotate, then translate: a scaled +X ends up rotated, then moved.
    Pose turn;
    turn.rotation.y = glm::half_pi<float>();
    turn.scale = glm::vec3(2.0f);
    expectNear(modelMatrix({1, 0, 0}, turn) * glm::vec4(1, 0, 0, 1), glm::vec4(1, 0, -2, 1), 1e-6f);
}

TEST(Matrices, RestPoseGivesPureTranslation) {
    EXPECT_EQ(modelMatrix({-1, 0, 0}, Pose{}), translationMatrix({-1, 0, 0}));
    EXPECT_EQ(modelMatrix({0, 0, 0}, Pose{}), glm::mat4(1.0f));
}

}  // namespace
}  // namespace crystals
