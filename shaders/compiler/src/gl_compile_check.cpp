#include "gl_compile_check.hpp"

#include <glslang/Public/ResourceLimits.h>

#include "compile_log.hpp"

namespace glsl::detail {

void checkCompilesForGl(const Source& source, EShLanguage stage) {
    const char* text = source.text.c_str();
    glslang::TShader shader(stage);
    shader.setStrings(&text, 1);
    // No client: plain GLSL, as an OpenGL driver compiles it (no SPIR-V, no GL_ARB_gl_spirv rules).
    shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientNone, 0);
    shader.setEnvTarget(glslang::EShTargetNone, glslang::EShTargetSpv_1_0);
    const bool ok =
        shader.parse(GetDefaultResources(), 330, ECoreProfile, false, false, EShMsgDefault);
    if (ok) return;
    Messages messages;
    collectLog(shader.getInfoLog(), source.path, messages);
    throwUnless(false, messages, source.path + ": compile failed");
}

}  // namespace glsl::detail
