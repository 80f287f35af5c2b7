// compileProgram's bindings and locations where glslang's per-stage mapping does not give them
// alone: samplers numbered across the stages, vertex inputs with and without a location.
#include <gtest/gtest.h>

#include "test_programs.hpp"

namespace {

using namespace shader_test;

std::vector<glsl::VertexInput> inputsOf(const std::string& vert) {
    const glsl::Program p = compile(vert, kColour);
    EXPECT_EQ(validateSpirv(p.vertexSpirv), "");
    const auto locations = decorations(disassemble(p.vertexSpirv), "Location");
    for (const glsl::VertexInput& in : p.reflection.vertexInputs)
        EXPECT_EQ(locations.at(in.name), in.location) << in.name;
    return p.reflection.vertexInputs;
}

TEST(Samplers, TheVertexStagesFirstThenTheFragmentStagesInDeclarationOrder) {
    // The vertex stage declares its samplers late and uses them in the other order.
    const std::string vert = R"(#version 330 core
layout(location = 0) in vec2 position;
uniform float u0; uniform float u1; uniform float u2; uniform float u3;
uniform sampler2D late;
uniform sampler2D later;
out vec2 uv;
void main() {
    uv = position;
    gl_Position = vec4(position, texture(later, uv).r + texture(late, uv).r + u0 + u1 + u2 + u3,
                       1.0);
}
)";
    const std::string frag = R"(#version 330 core
uniform sampler2D early;
uniform sampler2D unused;
uniform sampler2D later;
uniform samplerCube cube;
in vec2 uv;
out vec4 c;
void main() { c = texture(cube, vec3(uv, 1.0)) + texture(later, uv) + texture(early, uv); }
)";
    const glsl::Program p = compile(vert, frag);
    const std::vector<glsl::Sampler> expected{{"late", SamplerKind::Sampler2D, 1},
                                              {"later", SamplerKind::Sampler2D, 2},
                                              {"early", SamplerKind::Sampler2D, 3},
                                              {"cube", SamplerKind::SamplerCube, 4}};
    EXPECT_EQ(p.reflection.samplers, expected);
    const auto vs = decorations(disassemble(p.vertexSpirv), "Binding");
    const auto fs = decorations(disassemble(p.fragmentSpirv), "Binding");
    EXPECT_EQ(vs.at("late"), 1u);
    EXPECT_EQ(vs.at("later"), 2u);
    EXPECT_EQ(fs.at("later"), 2u);
    EXPECT_EQ(fs.at("early"), 3u);
    EXPECT_EQ(fs.at("cube"), 4u);
    // `unused` is declared in the fragment SPIR-V (glslang keeps it, at binding 0) and sampled by
    // nothing: neither the reflection nor its check counts it.
    for (const std::string& m :
         glsl::reflectionMismatches(p.reflection, p.vertexSpirv, p.fragmentSpirv))
        ADD_FAILURE() << m;
    EXPECT_EQ(validateSpirv(p.vertexSpirv), "");
    EXPECT_EQ(validateSpirv(p.fragmentSpirv), "");
}

TEST(Samplers, ASamplerUsedOnlyInCodeThatNeverRunsIsStillBound) {
    const std::string frag = R"(#version 330 core
uniform sampler2D liveTex;
uniform sampler2D deadTex;
out vec4 o;
void main() { o = texture(liveTex, vec2(0.5)); if (false) o += texture(deadTex, vec2(0.0)); }
)";
    const glsl::Program p = compile(kPassVert, frag);
    const auto fs = decorations(disassemble(p.fragmentSpirv), "Binding");
    ASSERT_EQ(p.reflection.samplers.size(), 2u);
    for (const glsl::Sampler& s : p.reflection.samplers) EXPECT_EQ(fs.at(s.name), s.binding);
    EXPECT_NE(fs.at("liveTex"), fs.at("deadTex"));
    EXPECT_EQ(validateSpirv(p.fragmentSpirv), "");
    EXPECT_TRUE(glsl::reflectionMismatches(p.reflection, p.vertexSpirv, p.fragmentSpirv).empty());
}

TEST(VertexInputs, WithoutALocationTheyTakeTheFreeOnesInDeclarationOrder) {
    using T = UniformType;
    EXPECT_EQ(inputsOf("#version 330 core\nin vec3 a;\nin vec2 b;\nin ivec3 i;\nin uvec2 u;\n"
                       "in uint w;\nvoid main() { gl_Position = vec4(a, b.x + float(i.x) + "
                       "float(u.y) + float(w)); }\n"),
              (std::vector<glsl::VertexInput>{{"a", 0, T::Vec3},
                                              {"b", 1, T::Vec2},
                                              {"i", 2, T::IVec3},
                                              {"u", 3, T::UVec2},
                                              {"w", 4, T::UInt}}));
    // glslang's own per-stage mapper would put b at 0 with a.
    EXPECT_EQ(
        inputsOf("#version 330 core\nlayout(location = 0) in vec3 a;\nin vec2 b;\n"
                 "in vec3 c;\nvoid main() { gl_Position = vec4(a + c, b.x); }\n"),
        (std::vector<glsl::VertexInput>{{"a", 0, T::Vec3}, {"b", 1, T::Vec2}, {"c", 2, T::Vec3}}));
    EXPECT_EQ(
        inputsOf("#version 330 core\nin vec3 a;\nlayout(location = 1) in vec2 b;\n"
                 "in vec4 d;\nvoid main() { gl_Position = vec4(a, b.x + d.x); }\n"),
        (std::vector<glsl::VertexInput>{{"a", 0, T::Vec3}, {"b", 1, T::Vec2}, {"d", 2, T::Vec4}}));
    EXPECT_EQ(
        inputsOf("#version 330 core\nlayout(location = 5) in vec3 a;\nin vec2 b;\n"
                 "in vec4 d;\nvoid main() { gl_Position = vec4(a, b.x + d.x); }\n"),
        (std::vector<glsl::VertexInput>{{"b", 0, T::Vec2}, {"d", 1, T::Vec4}, {"a", 5, T::Vec3}}));
}

TEST(VertexInputs, MatricesAndArraysAreRefusedAsGlslangSpellsThem) {
    EXPECT_EQ(compileErrorOf("#version 330 core\nlayout(location = 0) in mat4 m;\n"
                             "void main() { gl_Position = m[0]; }\n",
                             kColour),
              "test/a.vert: vertex input 'm': type mat4x4 is not supported");
    EXPECT_EQ(compileErrorOf("#version 330 core\nin float f[2];\n"
                             "void main() { gl_Position = vec4(f[0], f[1], 0.0, 1.0); }\n",
                             kColour),
              "test/a.vert: vertex input 'f': type float[2] is not supported");
}

}  // namespace
