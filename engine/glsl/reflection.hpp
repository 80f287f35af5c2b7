// What the engine needs to know of a linked program (see glsl/program.hpp): which uniforms the
// program uses, from glslang's public reflection; their types, the samplers and the vertex
// inputs from the SPIR-V modules, once mapped (io_mapping). The uniforms' offsets are glslang's:
// applyBlockLayout sets the SPIR-V's.
#pragma once

#include <string>

#include "glsl/compile_log.hpp"
#include "glsl/program.hpp"
#include "glsl/spirv_interface.hpp"

namespace glslang {
class TProgram;
}

namespace glsl::detail {

// Throws CompileError for what a program may not use: uniform blocks, struct uniforms, sampler
// and vertex input types other than those of glsl/program.hpp.
Reflection reflect(const glslang::TProgram& program, const ModuleInterface& vertex,
                   const ModuleInterface& fragment, const StagePaths& paths);

// glslang's reflection names arrays "a[0]": the engine (and the SPIR-V) names them "a".
std::string reflectedName(std::string name);

}  // namespace glsl::detail
