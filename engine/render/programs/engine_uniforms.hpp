// What the engine fills in every effect, by name (docs/effects.md): the uniforms post_chain
// sets each frame and the samplers it binds.
#pragma once

#include <algorithm>
#include <iterator>
#include <string_view>

#include "glsl/program.hpp"

namespace crystals {

struct EngineUniform {
    const char* name;
    glsl::UniformType type;
};
inline constexpr EngineUniform kEngineUniforms[] = {{"time", glsl::UniformType::Float},
                                                    {"frame", glsl::UniformType::Int},
                                                    {"resolution", glsl::UniformType::Vec2},
                                                    {"mouse", glsl::UniformType::Vec2}};
inline constexpr const char* kEngineSamplers[] = {"screenTexture", "depthTexture"};

// True for a name the engine sets (a uniform above or a sampler it binds).
inline bool isEngineName(std::string_view name) {
    return std::any_of(std::begin(kEngineUniforms), std::end(kEngineUniforms),
                       [&](const EngineUniform& e) { return name == e.name; }) ||
           std::any_of(std::begin(kEngineSamplers), std::end(kEngineSamplers),
                       [&](const char* s) { return name == s; });
}

}  // namespace crystals
