// compileProgram on the built-in programs: valid SPIR-V, stages that agree with the
// reflection, the shared uniform block; what a compile keeps.
#include <gtest/gtest.h>

#include <set>

#include "test_programs.hpp"

namespace {

using namespace shader_test;

class BuiltinProgramTest : public testing::TestWithParam<BuiltinProgram> {};

TEST_P(BuiltinProgramTest, CompilesToValidVulkanSpirv) {
    const glsl::Program p = compileBuiltin(GetParam().name);
    ASSERT_FALSE(p.vertexSpirv.empty());
    ASSERT_FALSE(p.fragmentSpirv.empty());
    EXPECT_EQ(p.vertexSpirv[0], 0x07230203u);
    EXPECT_EQ(validateSpirv(p.vertexSpirv), "");
    EXPECT_EQ(validateSpirv(p.fragmentSpirv), "");
    EXPECT_EQ(p.reflection.fragmentOutputs, 1u);
    EXPECT_EQ(p.reflection.uniformBlockBinding, 0u);
    EXPECT_TRUE(p.warnings.empty()) << p.warnings.front();
}

// Every stage that declares the uniform block declares the same one: same members, same
// offsets, the ones the reflection gives, at set 0 binding 0. Samplers are where it says.
TEST_P(BuiltinProgramTest, StagesAgreeWithTheReflection) {
    const glsl::Program p = compileBuiltin(GetParam().name);
    const glsl::Reflection& r = p.reflection;
    std::map<std::string, uint32_t> expected;
    for (const glsl::Uniform& u : r.uniforms) expected[u.name] = u.offset;

    int stagesWithBlock = 0;
    std::map<std::string, uint32_t> samplerBindings;
    for (const auto* spirv : {&p.vertexSpirv, &p.fragmentSpirv}) {
        const std::string text = disassemble(*spirv);
        const auto offsets = blockOffsets(text, "CrystalsUniforms");
        const auto bindings = decorations(text, "Binding");
        const auto sets = decorations(text, "DescriptorSet");
        if (!offsets.empty()) {
            ++stagesWithBlock;
            EXPECT_EQ(offsets, expected);
            ASSERT_EQ(bindings.count(""), 1u) << "the block instance is anonymous";
            EXPECT_EQ(bindings.at(""), 0u);
            EXPECT_EQ(sets.at(""), 0u);
        }
        for (const auto& [name, binding] : bindings) {
            if (name.empty()) continue;
            samplerBindings[name] = binding;
            EXPECT_EQ(sets.at(name), 0u) << name;
        }
    }
    EXPECT_EQ(stagesWithBlock > 0, r.uniformBlockSize > 0);
    EXPECT_EQ(r.uniformBlockSize > 0, !r.uniforms.empty());
    std::map<std::string, uint32_t> reflected;
    for (const glsl::Sampler& s : r.samplers) reflected[s.name] = s.binding;
    EXPECT_EQ(samplerBindings, reflected);
}

// Uniforms are std140, distinct, inside the block, in block order.
TEST_P(BuiltinProgramTest, UniformLayoutIsCoherent) {
    const glsl::Reflection r = compileBuiltin(GetParam().name).reflection;
    EXPECT_EQ(r.uniformBlockSize % 16, 0u);
    std::set<uint32_t> bindings;
    for (size_t i = 0; i < r.uniforms.size(); ++i) {
        const glsl::Uniform& u = r.uniforms[i];
        EXPECT_LE(u.offset + u.size, r.uniformBlockSize) << u.name;
        if (i > 0) {
            const glsl::Uniform& prev = r.uniforms[i - 1];
            EXPECT_GE(u.offset, prev.offset + prev.size) << u.name << " overlaps " << prev.name;
        }
        EXPECT_EQ(r.findUniform(u.name), &u);
    }
    for (const glsl::Sampler& s : r.samplers) {
        EXPECT_GE(s.binding, 1u) << s.name;
        EXPECT_TRUE(bindings.insert(s.binding).second) << s.name;
        EXPECT_EQ(r.findSampler(s.name), &s);
    }
}

INSTANTIATE_TEST_SUITE_P(Builtins, BuiltinProgramTest, testing::ValuesIn(kBuiltins),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(CrystalProgram, ReflectsEveryUniformWithStd140Offsets) {
    const glsl::Reflection r = compileBuiltin("crystal").reflection;
    // std140: mat4 64 bytes, mat3 three 16-byte columns, vec3 16-aligned, a float may follow a
    // vec3 in its last 4 bytes.
    expectUniform(r, "model", UniformType::Mat4, 0, 64);
    expectUniform(r, "view", UniformType::Mat4, 64, 64);
    expectUniform(r, "proj", UniformType::Mat4, 128, 64);
    expectUniform(r, "normalMatrix", UniformType::Mat3, 192, 48);
    expectUniform(r, "lightPosition", UniformType::Vec3, 240, 12);
    expectUniform(r, "eyePosition", UniformType::Vec3, 256, 12);
    expectUniform(r, "ambient", UniformType::Vec3, 272, 12);
    expectUniform(r, "refractionRatio", UniformType::Float, 284, 4);
    expectUniform(r, "refractionMix", UniformType::Float, 288, 4);
    EXPECT_EQ(r.uniforms.size(), 9u);
    EXPECT_EQ(r.uniformBlockSize, 304u);
    EXPECT_EQ(r.findUniform("missing"), nullptr);

    ASSERT_EQ(r.samplers.size(), 1u);
    EXPECT_EQ(r.samplers[0].name, "skybox");
    EXPECT_EQ(r.samplers[0].kind, SamplerKind::SamplerCube);
    EXPECT_EQ(r.samplers[0].binding, 1u);
    EXPECT_EQ(r.findSampler("screenTexture"), nullptr);

    const std::vector<glsl::VertexInput> inputs{{"position", 0, UniformType::Vec3},
                                                {"texCoord", 1, UniformType::Vec2},
                                                {"normal", 2, UniformType::Vec3}};
    EXPECT_EQ(r.vertexInputs, inputs);  // texCoord is declared though unused
}

TEST(CrystalProgram, BothStagesCarryTheWholeBlock) {
    // The vertex stage uses only the matrices, the fragment stage only the lighting terms: the
    // link gives both the union, with the same layout.
    const glsl::Program p = compileBuiltin("crystal");
    const auto vs = blockOffsets(disassemble(p.vertexSpirv), "CrystalsUniforms");
    const auto fs = blockOffsets(disassemble(p.fragmentSpirv), "CrystalsUniforms");
    EXPECT_EQ(vs.size(), 9u);
    EXPECT_EQ(vs, fs);
}

TEST(SkyboxProgram, Reflection) {
    const glsl::Reflection r = compileBuiltin("skybox").reflection;
    expectUniform(r, "proj", UniformType::Mat4, 0, 64);
    expectUniform(r, "view", UniformType::Mat4, 64, 64);
    expectUniform(r, "skyLod", UniformType::Float, 128, 4);
    EXPECT_EQ(r.uniformBlockSize, 144u);  // rounded up to 16
    const glsl::Sampler* s = r.findSampler("skybox");
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->kind, SamplerKind::SamplerCube);
    EXPECT_GE(s->binding, 1u);
    EXPECT_EQ(r.vertexInputs, (std::vector<glsl::VertexInput>{{"position", 0, UniformType::Vec3}}));
}

TEST(PostPrograms, Reflection) {
    for (const char* name : {"copy", "invert"}) {
        const glsl::Reflection r = compileBuiltin(name).reflection;
        EXPECT_EQ(r.uniformBlockSize, 0u) << name;
        EXPECT_TRUE(r.uniforms.empty()) << name;
        EXPECT_TRUE(r.vertexInputs.empty()) << name;
        ASSERT_EQ(r.samplers.size(), 1u) << name;
        EXPECT_EQ(r.samplers[0], (glsl::Sampler{"screenTexture", SamplerKind::Sampler2D, 1}));
    }
    const glsl::Reflection blur = compileBuiltin("blur").reflection;
    expectUniform(blur, "resolution", UniformType::Vec2, 0, 8);
    EXPECT_EQ(blur.uniformBlockSize, 16u);
    EXPECT_EQ(blur.samplers,
              (std::vector<glsl::Sampler>{{"screenTexture", SamplerKind::Sampler2D, 1}}));
}

TEST(FullscreenVertex, GlVertexIdBecomesVertexIndex) {
    const glsl::Program p = compileBuiltin("copy");
    const std::string text = disassemble(p.vertexSpirv);
    EXPECT_NE(text.find("BuiltIn VertexIndex"), std::string::npos);
    EXPECT_EQ(text.find("BuiltIn VertexId"), std::string::npos);
    // No vertex input at all: the engine draws 3 vertices without a vertex buffer.
    EXPECT_TRUE(decorations(text, "Location").count("TexCoords"));
    EXPECT_EQ(decorations(text, "Location").size(), 1u);
}

TEST(Programs, WarningsAreKeptWithPathAndLine) {
    const std::string frag =
        "#version 330 core\n#extension GL_crystals_nothing : warn\nout vec4 c;\n"
        "void main() { c = vec4(1.0); }\n";
    const glsl::Program p = compile(kPassVert, frag);
    ASSERT_EQ(p.warnings.size(), 1u);
    EXPECT_EQ(p.warnings[0].rfind("test/a.frag:2: warning: ", 0), 0u) << p.warnings[0];
}

TEST(Programs, NoOutputIsRecorded) {
    const glsl::Program p = compile(kPassVert, "#version 330 core\nvoid main() {}\n");
    EXPECT_EQ(p.reflection.fragmentOutputs, 0u);
}

TEST(Programs, RepeatedCompilesGiveTheSameResult) {
    const glsl::Program a = compileBuiltin("crystal");
    const glsl::Program b = compileBuiltin("crystal");
    EXPECT_EQ(a.vertexSpirv, b.vertexSpirv);
    EXPECT_EQ(a.fragmentSpirv, b.fragmentSpirv);
    EXPECT_EQ(a.reflection, b.reflection);
}

}  // namespace
