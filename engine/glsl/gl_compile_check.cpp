#include "glsl/gl_compile_check.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include "glsl/compile_log.hpp"

namespace glsl::detail {
namespace {

// Adds the stage's errors to `messages`; false if it does not compile.
bool compilesForGl(const Source& source, EShLanguage stage, Messages& messages) {
    const char* text = source.text.c_str();
    glslang::TShader shader(stage);
    shader.setStrings(&text, 1);
    // No client: plain GLSL, as an OpenGL driver compiles it (no SPIR-V, no GL_ARB_gl_spirv rules).
    shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientNone, 0);
    shader.setEnvTarget(glslang::EShTargetNone, glslang::EShTargetSpv_1_0);
    const bool ok =
        shader.parse(GetDefaultResources(), 330, ECoreProfile, false, false, EShMsgDefault);
    if (!ok) collectLog(shader.getInfoLog(), source.path, messages);
    return ok;
}

}  // namespace

void checkCompilesForGl(const Source& vertex, const Source& fragment) {
    Messages messages;
    const bool vsOk = compilesForGl(vertex, EShLangVertex, messages);
    const bool fsOk = compilesForGl(fragment, EShLangFragment, messages);
    throwUnless(vsOk && fsOk, messages, (vsOk ? fragment.path : vertex.path) + ": compile failed");
}

}  // namespace glsl::detail
