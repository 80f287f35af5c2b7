// compileProgram's uniforms: arrays, bools and integers with their std140 offsets, one shared
// uniform for both stages, samplers numbered from one, no sampler for an effect that never
// samples.
#include <gtest/gtest.h>

#include <set>

#include "support/effect_sources.hpp"
#include "test_programs.hpp"

namespace {

using namespace shader_test;

TEST(Generators, AnEffectThatNeverSamplesHasNoSampler) {
    // Declares screenTexture without using it, as a generator effect might.
    const std::string declared = crystals::test::kGeneratorWithUnusedSampler;
    const std::string undeclared = R"(#version 330 core
in vec2 TexCoords;
out vec4 FragColor;
void main() { FragColor = vec4(TexCoords, 0.0, 1.0); }
)";
    for (const std::string& frag : {declared, undeclared}) {
        const glsl::Program p = compile(kFullscreenVert, frag);
        EXPECT_TRUE(p.reflection.samplers.empty());
        EXPECT_EQ(p.reflection.findSampler("screenTexture"), nullptr);
        EXPECT_EQ(p.reflection.fragmentOutputs, 1u);
        EXPECT_EQ(validateSpirv(p.vertexSpirv), "");
        EXPECT_EQ(validateSpirv(p.fragmentSpirv), "");
    }
    const glsl::Program p = compile(kFullscreenVert, declared);
    expectUniform(p.reflection, "time", UniformType::Float, 0, 4);
}

TEST(Uniforms, ArraysBoolsAndIntegers) {
    const std::string frag = R"(#version 330 core
uniform float weights[3];
uniform vec3 colors[2];
uniform bool enabled;
uniform int count;
uniform ivec2 cell;
uniform uint mask;
uniform vec4 tint;
out vec4 c;
void main() {
    vec3 sum = vec3(0.0);
    for (int i = 0; i < count; ++i) sum += weights[i] * colors[i % 2];
    c = enabled ? vec4(sum, float(cell.x) + float(mask)) : tint;
}
)";
    const glsl::Program p = compile(kPassVert, frag);
    const glsl::Reflection& r = p.reflection;
    const glsl::Uniform* weights = r.findUniform("weights");
    ASSERT_NE(weights, nullptr);
    EXPECT_EQ(weights->type, UniformType::Float);
    EXPECT_EQ(weights->arrayCount, 3u);
    EXPECT_EQ(weights->arrayStride, 16u);  // std140: array elements are 16-aligned
    EXPECT_EQ(weights->size, 48u);
    const glsl::Uniform* colors = r.findUniform("colors");
    ASSERT_NE(colors, nullptr);
    EXPECT_EQ(colors->type, UniformType::Vec3);
    EXPECT_EQ(colors->arrayCount, 2u);
    EXPECT_EQ(colors->arrayStride, 16u);
    EXPECT_EQ(colors->size, 32u);
    ASSERT_NE(r.findUniform("enabled"), nullptr);
    EXPECT_EQ(r.findUniform("enabled")->type, UniformType::Bool);
    EXPECT_EQ(r.findUniform("enabled")->size, 4u);
    EXPECT_EQ(r.findUniform("count")->type, UniformType::Int);
    EXPECT_EQ(r.findUniform("cell")->type, UniformType::IVec2);
    EXPECT_EQ(r.findUniform("mask")->type, UniformType::UInt);
    EXPECT_EQ(r.findUniform("tint")->type, UniformType::Vec4);
    const auto offsets = blockOffsets(disassemble(p.fragmentSpirv), "CrystalsUniforms");
    for (const glsl::Uniform& u : r.uniforms) EXPECT_EQ(offsets.at(u.name), u.offset) << u.name;
    EXPECT_EQ(validateSpirv(p.fragmentSpirv), "");
}

TEST(Uniforms, SharedUniformAppearsOnceAndSamplersNumberFromOne) {
    const std::string vert = R"(#version 330 core
layout(location = 0) in vec2 position;
uniform vec2 scale;
uniform sampler2D heightMap;
out vec2 uv;
void main() {
    uv = position * scale;
    gl_Position = vec4(position * scale, texture(heightMap, position).r, 1.0);
}
)";
    const std::string frag = R"(#version 330 core
in vec2 uv;
uniform vec2 scale;
uniform float gain;
uniform sampler2D albedo;
uniform samplerCube environment;
uniform sampler2D heightMap;
out vec4 c;
void main() {
    c = texture(albedo, uv) * gain + texture(environment, vec3(uv * scale, 1.0))
        + texture(heightMap, uv);
}
)";
    const glsl::Program p = compile(vert, frag);
    const glsl::Reflection& r = p.reflection;
    int scales = 0;
    for (const glsl::Uniform& u : r.uniforms) scales += u.name == "scale";
    EXPECT_EQ(scales, 1);
    ASSERT_NE(r.findUniform("gain"), nullptr);
    std::set<uint32_t> bindings;
    for (const glsl::Sampler& s : r.samplers) bindings.insert(s.binding);
    EXPECT_EQ(bindings, (std::set<uint32_t>{1, 2, 3}));
    ASSERT_NE(r.findSampler("environment"), nullptr);
    EXPECT_EQ(r.findSampler("environment")->kind, SamplerKind::SamplerCube);
    // heightMap, used by both stages, has one binding in both.
    const auto vsBindings = decorations(disassemble(p.vertexSpirv), "Binding");
    const auto fsBindings = decorations(disassemble(p.fragmentSpirv), "Binding");
    EXPECT_EQ(vsBindings.at("heightMap"), r.findSampler("heightMap")->binding);
    EXPECT_EQ(fsBindings.at("heightMap"), r.findSampler("heightMap")->binding);
    EXPECT_EQ(fsBindings.at("albedo"), r.findSampler("albedo")->binding);
    EXPECT_EQ(validateSpirv(p.vertexSpirv), "");
    EXPECT_EQ(validateSpirv(p.fragmentSpirv), "");
}

}  // namespace
