// Fuzz target: the .reflect parser (glsl::parseReflection), as the engine reads a program's
// reflection from an archive. What it accepts must serialise and parse back to the same value,
// and compare with a program's SPIR-V (glsl::reflectionMismatches, which the engine runs next)
// without throwing: the modules are valid.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "glsl/program.hpp"

namespace {

// A program with each kind of interface: a uniform block, a sampler, a vertex input, a varying.
const glsl::Program& program() {
    static const glsl::Program p = glsl::compileProgram(
        {"fuzz.vert",
         "#version 330 core\nlayout(location = 0) in vec2 corner;\nuniform float scale;\n"
         "out vec2 TexCoords;\nvoid main() {\n  TexCoords = corner;\n"
         "  gl_Position = vec4(corner * scale, 0.0, 1.0);\n}\n"},
        {"fuzz.frag",
         "#version 330 core\nin vec2 TexCoords;\nuniform sampler2D screenTexture;\n"
         "uniform vec3 tint;\nout vec4 FragColor;\nvoid main() {\n"
         "  FragColor = vec4(texture(screenTexture, TexCoords).rgb * tint, 1.0);\n}\n"});
    return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    glsl::Reflection parsed;
    try {
        parsed = glsl::parseReflection(text, "fuzz.reflect");
    } catch (const std::runtime_error&) {
        return 0;
    }
    if (glsl::parseReflection(glsl::serializeReflection(parsed), "again") != parsed)
        __builtin_trap();  // accepted text that does not round-trip
    const glsl::Program& p = program();
    // Throws only on a malformed module; these are valid: any exception escapes and fails.
    (void)glsl::reflectionMismatches(parsed, p.vertexSpirv, p.fragmentSpirv);
    return 0;
}
