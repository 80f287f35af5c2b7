// The overlay's sliders of an effect's own uniforms (render/programs/effect_uniforms.hpp), as plain
// data: one per float component. The range is [0, 2v] around a value v > 0 given by --uniform,
// [2v, 0] around a v < 0, and [0, 1] when none was given (or it was 0); it stays put while the
// slider moves the value.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "render/programs/effect_uniforms.hpp"

namespace crystals {

struct UniformSlider {
    std::string label;   // "gain"; "tint.x", "tint.y"... for a vector's components
    size_t uniform = 0;  // in the effect's own uniforms
    uint32_t component = 0;
    float value = 0.0f, min = 0.0f, max = 1.0f;
    bool operator==(const UniformSlider&) const = default;
};

// A slider moved: component `component` of own uniform `uniform` of effect `effect`.
struct UniformMove {
    size_t effect = 0, uniform = 0;
    uint32_t component = 0;
    float value = 0.0f;
};

std::vector<UniformSlider> uniformSliders(const std::vector<OwnUniform>& own);

}  // namespace crystals
