// What the engine needs to know of a linked program (see glsl/program.hpp), from glslang's
// reflection. The uniforms' offsets are glslang's: applyBlockLayout sets the SPIR-V's.
#pragma once

#include "glsl/compile_log.hpp"
#include "glsl/program.hpp"

namespace glslang {
class TProgram;
}

namespace glsl::detail {

// Throws CompileError for what a program may not use: uniform blocks, struct uniforms, sampler
// and vertex input types other than those of glsl/program.hpp.
Reflection reflect(const glslang::TProgram& program, const StagePaths& paths);

}  // namespace glsl::detail
