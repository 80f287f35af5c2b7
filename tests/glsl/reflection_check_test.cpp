// reflectionMismatches both ways: hand-made lying reflections of compiled programs, each caught
// with a message naming what the reflection and the SPIR-V say. A reflection that left out
// the uniform block of a module using one was accepted (a crash in lavapipe under validation).
#include <gtest/gtest.h>

#include <algorithm>

#include "glsl/program.hpp"
#include "support.hpp"

namespace {

using glsl::Reflection;

const glsl::Program& crystal() {
    static const glsl::Program p =
        glsl::compileProgram(shader_test::builtinSource("scene/crystal.vert"),
                             shader_test::builtinSource("scene/crystal.frag"));
    return p;
}

const glsl::Program& copy() {
    static const glsl::Program p =
        glsl::compileProgram(shader_test::builtinSource("post/fullscreen.vert"),
                             shader_test::builtinSource("post/copy.frag"));
    return p;
}

// The mismatches of `r` (the program's reflection, edited) against the program's modules.
std::vector<std::string> lies(const glsl::Program& p, const Reflection& r) {
    return glsl::reflectionMismatches(r, p.vertexSpirv, p.fragmentSpirv);
}

// The text of the program's reflection with `from` replaced by `to`, parsed back.
Reflection edited(const glsl::Program& p, const std::string& from, const std::string& to) {
    std::string text = glsl::serializeReflection(p.reflection);
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << text;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return glsl::parseReflection(text, "lying.reflect");
}

std::string listed(const std::vector<std::string>& found) {
    std::string s;
    for (const std::string& f : found) s += "\n  " + f;
    return s.empty() ? " (none)" : s;
}

// EXPECTs `found` holds `message`, showing what it holds when it does not.
#define EXPECT_HOLDS(found, message)                                                  \
    do {                                                                              \
        const std::vector<std::string> all = (found);                                 \
        EXPECT_NE(std::find(all.begin(), all.end(), std::string(message)), all.end()) \
            << "lacks \"" << (message) << "\"; found:" << listed(all);                \
    } while (0)

// The mismatches of the program's reflection with `from` replaced by `to` hold `message`.
void expectEditCaught(const glsl::Program& p, const std::string& from, const std::string& to,
                      const std::string& message) {
    EXPECT_HOLDS(lies(p, edited(p, from, to)), message);
}

TEST(ReflectionCheck, TheCompilersOwnReflectionAgrees) {
    EXPECT_TRUE(lies(crystal(), crystal().reflection).empty());
    EXPECT_TRUE(lies(copy(), copy().reflection).empty());
}

TEST(ReflectionCheck, NoBlockForModulesThatUseOne) {
    Reflection r = crystal().reflection;
    r.uniforms.clear();
    r.uniformBlockSize = 0;
    EXPECT_HOLDS(lies(crystal(), r),
                 ("uniform block: the SPIR-V uses one (set 0 binding 0, members model, view, "
                  "proj, normalMatrix, lightPosition, eyePosition, ambient, refractionRatio, "
                  "refractionMix), the reflection declares none"));
}

TEST(ReflectionCheck, AMemberLeftOut) {
    expectEditCaught(crystal(), "uniform refractionMix float 288 4 1 0\n", "",
                     "uniform 'refractionMix': in the SPIR-V's uniform block (offset 288), not "
                     "in the reflection");
}

TEST(ReflectionCheck, AMemberThatIsNotThere) {
    expectEditCaught(crystal(), "uniform refractionMix float 288 4 1 0\n",
                     "uniform refractionMix float 288 4 1 0\nuniform gain float 292 4 1 0\n",
                     "uniform 'gain': not in the SPIR-V's uniform block");
}

TEST(ReflectionCheck, ABlockThatIsNotThere) {
    expectEditCaught(copy(), "block 0 0\n", "block 0 16\nuniform gain float 0 4 1 0\n",
                     "uniform block: the reflection declares one of 16 bytes, the SPIR-V none");
}

TEST(ReflectionCheck, TheBlocksSizeAndBinding) {
    expectEditCaught(crystal(), "block 0 304\n", "block 0 320\n",
                     "uniform block: size 320 in the reflection, 304 from the SPIR-V's members");
    expectEditCaught(crystal(), "block 0 304\n", "block 3 304\n",
                     "uniform block: binding 3 in the reflection, set 0 binding 0 in the SPIR-V");
}

TEST(ReflectionCheck, AMembersType) {
    expectEditCaught(crystal(), "uniform refractionMix float 288 4 1 0\n",
                     "uniform refractionMix int 288 4 1 0\n",
                     "uniform 'refractionMix': type int in the reflection, float in the SPIR-V");
}

TEST(ReflectionCheck, SamplersBothWays) {
    expectEditCaught(copy(), "sampler screenTexture sampler2D 1\n", "",
                     "sampler 'screenTexture': in the SPIR-V (binding 1), not in the reflection");
    expectEditCaught(copy(), "sampler screenTexture sampler2D 1\n",
                     "sampler screenTexture sampler2D 1\nsampler noise sampler2D 2\n",
                     "sampler 'noise': in the reflection, not in the SPIR-V");
    expectEditCaught(crystal(), "sampler skybox samplerCube 1\n", "sampler skybox sampler2D 1\n",
                     "sampler 'skybox': sampler2D in the reflection, samplerCube in the SPIR-V");
    expectEditCaught(
        crystal(), "sampler skybox samplerCube 1\n", "sampler skybox samplerCube 2\n",
        "sampler 'skybox': binding 2 in the reflection, set 0 binding 1 in the SPIR-V");
}

TEST(ReflectionCheck, VertexInputsBothWaysWithTheirTypes) {
    expectEditCaught(crystal(), "input texCoord 1 vec2\n", "input texCoord 1 vec4\n",
                     "vertex input 'texCoord': type vec4 in the reflection, vec2 in the SPIR-V");
    expectEditCaught(crystal(), "input texCoord 1 vec2\n", "",
                     "vertex input 'texCoord': in the SPIR-V, not in the reflection");
    expectEditCaught(copy(), "outputs 1\n", "input corner 0 vec2\noutputs 1\n",
                     "vertex input 'corner': in the reflection, not in the SPIR-V");
}

TEST(ReflectionCheck, FragmentOutputs) {
    expectEditCaught(copy(), "outputs 1\n", "outputs 0\n",
                     "fragment outputs: 0 in the reflection, 1 in the SPIR-V");
}

// Stages of two programs: the fragment stage reads what the vertex stage does not write there.
TEST(ReflectionCheck, FragmentInputsTheVertexStageDoesNotWrite) {
    const auto found =
        glsl::reflectionMismatches(copy().reflection, crystal().vertexSpirv, copy().fragmentSpirv);
    EXPECT_HOLDS(found, ("fragment input 'TexCoords' (vec2, location 0): the vertex output "
                         "there is 'worldPosition' (vec3)"));
}

}  // namespace
