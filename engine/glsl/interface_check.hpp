// The stages' interfaces as the SPIR-V declares them.
#pragma once

#include "glsl/compile_log.hpp"
#include "glsl/spirv_interface.hpp"

namespace glsl::detail {

// Varyings are matched by name, as a GL linker does: throws CompileError unless every fragment
// input is written by the vertex shader at the location glslang gave both, and the fragment
// shader has at most one output, at location 0.
void checkInterfaces(const ModuleInterface& vertex, const ModuleInterface& fragment,
                     const StagePaths& paths);

}  // namespace glsl::detail
