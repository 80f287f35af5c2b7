// The default uniform block: every loose non-opaque uniform of a program, std140.
#pragma once

#include <cstdint>

#include "glsl/compile_log.hpp"
#include "glsl/program.hpp"
#include "glsl/spirv_interface.hpp"

namespace glsl::detail {

inline constexpr const char* kUniformBlockName = "CrystalsUniforms";
inline constexpr uint32_t kUniformBlockBinding = 0;

// The size of one element.
uint32_t std140Size(UniformType type);

// Sets the uniforms' offsets and array strides, and the block's size, to those of the SPIR-V
// modules (what the GPU reads); both stages that declare the block must declare the same one.
void applyBlockLayout(const ModuleInterface& vertex, const ModuleInterface& fragment,
                      const StagePaths& paths, Reflection& r);

}  // namespace glsl::detail
