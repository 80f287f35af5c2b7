// One stage parsed as an OpenGL driver would (GLSL 330 core, no SPIR-V rules), before the relaxed
// Vulkan compile: GL's own errors for source that GL refuses. Under the relaxed Vulkan rules
// glslang crashes on some of it (a loose uniform redeclared in a list, glslang 11.13).
#pragma once

#include "glsl/program.hpp"

namespace glsl::detail {

// Throws CompileError with glslang's errors of both stages ("PATH:LINE: ...") when either does
// not compile for OpenGL. Warnings are left to the Vulkan compile, which reports them too.
void checkCompilesForGl(const Source& vertex, const Source& fragment);

}  // namespace glsl::detail
