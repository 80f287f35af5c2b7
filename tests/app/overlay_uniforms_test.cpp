// The overlay's sliders of an effect's own uniforms (app/overlay/overlay_uniforms): one per float
// component, with the documented range: [0, 2v] around a --uniform value v > 0, [2v, 0]
// around v < 0, [0, 1] when none was given or it was 0; the range stays while the value moves.
#include <gtest/gtest.h>

#include "app/overlay/overlay_uniforms.hpp"

namespace crystals {
namespace {

TEST(OverlayUniforms, OneSliderPerComponentWithItsRange) {
    const std::vector<OwnUniform> own = {
        {"gain", 1, {1.5f}, {1.5f}, true},
        {"tint", 3, {0.2f, -0.4f, 0.0f}, {0.2f, -0.4f, 0.0f}, true},
        {"unset", 2, {}, {}, false},
    };
    const std::vector<UniformSlider> expected = {
        {"gain", 0, 0, 1.5f, 0.0f, 3.0f},     {"tint.x", 1, 0, 0.2f, 0.0f, 0.4f},
        {"tint.y", 1, 1, -0.4f, -0.8f, 0.0f}, {"tint.z", 1, 2, 0.0f, 0.0f, 1.0f},
        {"unset.x", 2, 0, 0.0f, 0.0f, 1.0f},  {"unset.y", 2, 1, 0.0f, 0.0f, 1.0f},
    };
    EXPECT_EQ(uniformSliders(own), expected);
}

TEST(OverlayUniforms, TheRangeStaysWhileTheValueMoves) {
    const std::vector<OwnUniform> moved = {{"gain", 1, {2.9f}, {1.5f}, true},
                                           {"fresh", 1, {0.7f}, {}, false}};
    const std::vector<UniformSlider> expected = {{"gain", 0, 0, 2.9f, 0.0f, 3.0f},
                                                 {"fresh", 1, 0, 0.7f, 0.0f, 1.0f}};
    EXPECT_EQ(uniformSliders(moved), expected);
}

TEST(OverlayUniforms, NoOwnUniformsNoSliders) {
    EXPECT_TRUE(uniformSliders({}).empty());
}

}  // namespace
}  // namespace crystals
