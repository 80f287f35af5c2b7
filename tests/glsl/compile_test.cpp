// compileProgram: the built-in programs, the shared uniform block, varyings, errors.
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "glsl/program.hpp"
#include "support.hpp"

namespace {

using glsl::CompileError;
using glsl::SamplerKind;
using glsl::UniformType;
using shader_test::blockOffsets;
using shader_test::builtinSource;
using shader_test::decorations;
using shader_test::disassemble;
using shader_test::validateSpirv;

struct BuiltinProgram {
    const char* name;
    const char* vert;
    const char* frag;
};

const BuiltinProgram kBuiltins[] = {
    {"crystal", "scene/crystal.vert", "scene/crystal.frag"},
    {"skybox", "scene/skybox.vert", "scene/skybox.frag"},
    {"copy", "post/fullscreen.vert", "post/copy.frag"},
    {"invert", "post/fullscreen.vert", "post/invert.frag"},
    {"blur", "post/fullscreen.vert", "post/blur.frag"},
};

glsl::Program compileBuiltin(const std::string& name) {
    for (const BuiltinProgram& p : kBuiltins)
        if (name == p.name)
            return glsl::compileProgram(builtinSource(p.vert), builtinSource(p.frag));
    throw std::runtime_error("no built-in program " + name);
}

glsl::Program compile(const std::string& vert, const std::string& frag) {
    return glsl::compileProgram({"test/a.vert", vert}, {"test/a.frag", frag});
}

// The compile error's message, or "" when it compiles.
std::string compileErrorOf(const std::string& vert, const std::string& frag) {
    try {
        compile(vert, frag);
    } catch (const CompileError& e) {
        return e.what();
    }
    return "";
}

// One message per line, each starting with one of the test paths.
void expectOneMessagePerLine(const std::string& error) {
    std::istringstream lines(error);
    std::string l;
    while (std::getline(lines, l)) EXPECT_EQ(l.rfind("test/a.", 0), 0u) << l;
}

const char* const kPassVert = R"(#version 330 core
layout(location = 0) in vec3 position;
void main() { gl_Position = vec4(position, 1.0); }
)";

const char* const kFullscreenVert = R"(#version 330 core
out vec2 TexCoords;
void main() {
    vec2 pos = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID >> 1) * 4 - 1));
    TexCoords = (pos + 1.0) / 2.0;
    gl_Position = vec4(pos, 0.0, 1.0);
}
)";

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

void expectUniform(const glsl::Reflection& r, const char* name, UniformType type, uint32_t offset,
                   uint32_t size) {
    const glsl::Uniform* u = r.findUniform(name);
    ASSERT_NE(u, nullptr) << name;
    EXPECT_EQ(u->type, type) << name;
    EXPECT_EQ(u->offset, offset) << name;
    EXPECT_EQ(u->size, size) << name;
    EXPECT_EQ(u->arrayCount, 1u) << name;
    EXPECT_EQ(u->arrayStride, 0u) << name;
}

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

TEST(Varyings, MatchedByNameNotByOrder) {
    const std::string vert = R"(#version 330 core
layout(location = 0) in vec3 position;
out vec3 first;
out float second;
out vec2 third;
void main() {
    first = position; second = 1.0; third = position.xy;
    gl_Position = vec4(position, 1.0);
}
)";
    // Declared in another order, and a subset.
    const std::string frag = R"(#version 330 core
in vec2 third;
in vec3 first;
out vec4 color;
void main() { color = vec4(first + vec3(third, 0.0), 1.0); }
)";
    const glsl::Program p = compile(vert, frag);
    const auto vs = decorations(disassemble(p.vertexSpirv), "Location");
    const auto fs = decorations(disassemble(p.fragmentSpirv), "Location");
    ASSERT_TRUE(fs.count("first") && fs.count("third"));
    EXPECT_EQ(fs.at("first"), vs.at("first"));
    EXPECT_EQ(fs.at("third"), vs.at("third"));
    EXPECT_NE(vs.at("first"), vs.at("third"));
    EXPECT_NE(vs.at("second"), vs.at("third"));
    EXPECT_EQ(fs.at("color"), 0u);
    EXPECT_EQ(validateSpirv(p.vertexSpirv), "");
    EXPECT_EQ(validateSpirv(p.fragmentSpirv), "");
}

TEST(Varyings, FragmentInputNotWrittenIsAnError) {
    const std::string frag = R"(#version 330 core
in vec3 nowhere;
out vec4 color;
void main() { color = vec4(nowhere, 1.0); }
)";
    const std::string error = compileErrorOf(kPassVert, frag);
    EXPECT_NE(error.find("nowhere"), std::string::npos) << error;
    EXPECT_NE(error.find("test/a.frag"), std::string::npos) << error;
}

TEST(Varyings, TypeMismatchIsALinkErrorNamingBothFiles) {
    const std::string vert = R"(#version 330 core
out vec3 v;
void main() { v = vec3(0.0); gl_Position = vec4(0.0); }
)";
    const std::string frag = R"(#version 330 core
in vec2 v;
out vec4 color;
void main() { color = vec4(v, 0.0, 1.0); }
)";
    const std::string error = compileErrorOf(vert, frag);
    EXPECT_EQ(error.rfind("test/a.vert + test/a.frag: ", 0), 0u) << error;
    EXPECT_NE(error.find("Types must match"), std::string::npos) << error;
    expectOneMessagePerLine(error);
}

TEST(Errors, SyntaxErrorReportsPathAndLine) {
    const std::string frag =
        "#version 330 core\n"
        "out vec4 color;\n"
        "void main() {\n"
        "    color = vec4(1.0) +;\n"  // line 4
        "}\n";
    const std::string error = compileErrorOf(kPassVert, frag);
    EXPECT_EQ(error.rfind("test/a.frag:4: ", 0), 0u) << error;
    EXPECT_EQ(error.find("ERROR"), std::string::npos) << error;
    EXPECT_EQ(error.find("0:4"), std::string::npos) << error;
}

TEST(Errors, UndeclaredIdentifierReportsItsLine) {
    for (int line = 3; line <= 9; line += 3) {
        std::string frag = "#version 330 core\nout vec4 color;\n";
        for (int i = 3; i < line; ++i) frag += "// filler\n";
        frag += "void main() { color = vec4(foo); }\n";  // at `line`
        const std::string error = compileErrorOf(kPassVert, frag);
        const std::string expected =
            "test/a.frag:" + std::to_string(line) + ": 'foo' : undeclared identifier";
        EXPECT_EQ(error.rfind(expected, 0), 0u) << error;
    }
}

TEST(Errors, EachStageNamesItsOwnFile) {
    const std::string vert = "#version 330 core\nvoid main() { gl_Position = bad; }\n";
    const std::string frag = "#version 330 core\nout vec4 c;\n\nvoid main() { c = vec4(worse); }\n";
    const std::string error = compileErrorOf(vert, frag);
    EXPECT_NE(error.find("test/a.vert:2: 'bad' : undeclared identifier"), std::string::npos)
        << error;
    EXPECT_NE(error.find("test/a.frag:4: 'worse' : undeclared identifier"), std::string::npos)
        << error;
    expectOneMessagePerLine(error);
}

TEST(Errors, MissingMainIsALinkErrorNamingBothFiles) {
    const std::string error = compileErrorOf(kPassVert, "#version 330 core\nout vec4 c;\n");
    EXPECT_NE(error.find("test/a.vert"), std::string::npos) << error;
    EXPECT_NE(error.find("test/a.frag"), std::string::npos) << error;
}

TEST(Errors, TwoFragmentOutputsNameTheFile) {
    const std::string frag = R"(#version 330 core
layout(location = 0) out vec4 color;
layout(location = 1) out vec4 glow;
void main() { color = vec4(1.0); glow = vec4(0.5); }
)";
    const std::string error = compileErrorOf(kPassVert, frag);
    EXPECT_EQ(error.rfind("test/a.frag: ", 0), 0u) << error;
    EXPECT_NE(error.find("fragment outputs"), std::string::npos) << error;
}

TEST(Errors, UnsupportedSamplerTypeNamesTheFile) {
    const std::string frag = R"(#version 330 core
uniform sampler3D volume;
out vec4 c;
void main() { c = texture(volume, vec3(0.5)); }
)";
    const std::string error = compileErrorOf(kPassVert, frag);
    EXPECT_EQ(error.rfind("test/a.frag: sampler 'volume'", 0), 0u) << error;
}

TEST(Errors, UnsupportedDeclarationsNameTheFile) {
    const std::pair<const char*, const char*> cases[] = {
        {"struct Light { vec3 pos; float power; };\nuniform Light light;\n"
         "void main() { c = vec4(light.pos * light.power, 1.0); }\n",
         "test/a.frag: uniform 'light.pos': struct uniforms are not supported"},
        {"uniform Block { vec4 x; };\nvoid main() { c = x; }\n",
         "test/a.frag: uniform block 'Block': only loose uniforms are supported"},
        {"uniform sampler2D t[2];\nvoid main() { c = texture(t[1], vec2(0.0)); }\n",
         "test/a.frag: sampler 't': arrays of samplers are not supported"},
        {"uniform sampler2DShadow s;\nvoid main() { c = vec4(texture(s, vec3(0.0))); }\n",
         "test/a.frag: sampler 's': type sampler2DShadow is not supported"},
    };
    for (const auto& [body, expected] : cases) {
        const std::string frag = std::string("#version 330 core\nout vec4 c;\n") + body;
        const std::string error = compileErrorOf(kPassVert, frag);
        EXPECT_EQ(error.rfind(expected, 0), 0u) << error;
        expectOneMessagePerLine(error);
    }
}

TEST(Errors, ConflictingUniformTypesAcrossStages) {
    const std::string vert = R"(#version 330 core
uniform vec3 tint;
void main() { gl_Position = vec4(tint, 1.0); }
)";
    const std::string frag = R"(#version 330 core
uniform vec4 tint;
out vec4 c;
void main() { c = tint; }
)";
    const std::string error = compileErrorOf(vert, frag);
    EXPECT_NE(error.find("tint"), std::string::npos) << error;
    expectOneMessagePerLine(error);
}

TEST(Generators, AnEffectThatNeverSamplesHasNoSampler) {
    // Declares screenTexture without using it, as a generator effect might.
    const std::string declared = R"(#version 330 core
in vec2 TexCoords;
uniform sampler2D screenTexture;
uniform float time;
out vec4 FragColor;
void main() { FragColor = vec4(TexCoords, 0.5 + 0.5 * sin(time), 1.0); }
)";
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

// spirvProblem: what the engine asks of every module before a driver sees it.
TEST(SpirvProblem, BuiltinModulesHaveNone) {
    for (const BuiltinProgram& b : kBuiltins) {
        const glsl::Program p = compileBuiltin(b.name);
        EXPECT_EQ(glsl::spirvProblem(p.vertexSpirv), "") << b.name;
        EXPECT_EQ(glsl::spirvProblem(p.fragmentSpirv), "") << b.name;
    }
}

TEST(SpirvProblem, NamesTheValidatorsFirstError) {
    const std::vector<uint32_t> good = compileBuiltin("copy").fragmentSpirv;
    std::vector<uint32_t> bound = good;
    bound[3] = 0xffffffffu;  // the id bound
    EXPECT_NE(glsl::spirvProblem(bound).find("not valid SPIR-V"), std::string::npos);
    EXPECT_NE(glsl::spirvProblem(bound).find("id bound"), std::string::npos);
    const std::vector<uint32_t> cut(good.begin(), good.begin() + good.size() / 2);
    EXPECT_NE(glsl::spirvProblem(cut).find("not valid SPIR-V"), std::string::npos);
    std::vector<uint32_t> garbage(good.begin(), good.begin() + 5);
    garbage.resize(64, 0x0005ffffu);
    EXPECT_NE(glsl::spirvProblem(garbage).find("not valid SPIR-V"), std::string::npos);
}

// Nested #defines doubling at each level: 26 of them (700 bytes) would expand to 400 million
// tokens in glslang's preprocessor; refused before it runs. Macros within the bound compile,
// nested calls and a macro passed to a macro among them.
TEST(MacroExpansion, BombIsRefusedBeforePreprocessing) {
    const std::string vert = "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";
    std::string bomb = "#version 330 core\nout vec4 c;\n#define A0 c.x\n";
    for (int i = 1; i <= 26; ++i)
        bomb += "#define A" + std::to_string(i) + " (A" + std::to_string(i - 1) + " + A" +
                std::to_string(i - 1) + ")\n";
    EXPECT_EQ(compileErrorOf(vert, bomb + "void main() { c = vec4(A26); }\n"),
              "test/a.frag: its macros may expand it beyond the limit of 65536 tokens (nested "
              "#defines multiply); refused before compiling");
    EXPECT_EQ(compileErrorOf(vert, bomb + "void main() { c = vec4(A10); }\n"), "");
    const std::string calls =
        "#version 330 core\nout vec4 c;\n#define D(x) (x + x)\n#define APPLY(f, x) f(x)\n"
        "#define G D\n";
    EXPECT_EQ(compileErrorOf(vert, calls + "void main() { c = vec4(APPLY(D, G(D(D(1.0))))); }\n"),
              "");
    const std::string deep = "D(D(D(D(D(D(D(D(D(D(D(D(D(D(D(D(1.0))))))))))))))))";
    EXPECT_EQ(compileErrorOf(vert, calls + "void main() { c = vec4(" + deep + "); }\n"),
              "test/a.frag: its macros may expand it beyond the limit of 65536 tokens (nested "
              "#defines multiply); refused before compiling");
    EXPECT_EQ(
        compileErrorOf(calls + "void main() { gl_Position = vec4(APPLY(G, " + deep + ")); }\n",
                       "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n"),
        "test/a.vert: its macros may expand it beyond the limit of 65536 tokens (nested "
        "#defines multiply); refused before compiling");
}

TEST(SpirvProblem, BoundsModuleSizeAndArrays) {
    std::vector<uint32_t> huge = compileBuiltin("copy").fragmentSpirv;
    huge.resize(glsl::kMaxSpirvWords + 1);
    EXPECT_EQ(glsl::spirvProblem(huge), std::to_string(huge.size() * 4) +
                                            " bytes of SPIR-V, beyond the limit of 1048576 bytes");
    const std::string vert = "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";
    auto withArray = [](const std::string& declaration) {
        return "#version 330 core\nout vec4 c;\nvoid main() {\n    " + declaration +
               "\n    a[0] = vec4(1.0);\n    c = a[0];\n}\n";
    };
    EXPECT_EQ(compileErrorOf(vert, withArray("vec4 a[65536];")), "");
    EXPECT_EQ(compileErrorOf(vert, withArray("vec4 a[100000];")),
              "test/a.frag: an array of 100000 elements, beyond the limit of 65536");
    // S declared by `structs`, used as `local` declares it.
    auto withStructs = [](const std::string& structs, const std::string& local) {
        return "#version 330 core\nout vec4 c;\n" + structs + "void main() {\n    " + local +
               "\n    s[0].a[0] = vec4(1.0);\n    c = s[0].a[0];\n}\n";
    };
    EXPECT_EQ(compileErrorOf(vert, withStructs("struct S { vec4 a[256]; };\n", "S s[256];")), "");
    EXPECT_EQ(
        compileErrorOf(vert, withStructs("struct S { vec4 a[256]; float b; };\n", "S s[256];")),
        "test/a.frag: an array of 65792 elements, beyond the limit of 65536");
    EXPECT_EQ(compileErrorOf(vert,
                             "#version 330 core\nout vec4 c;\n"
                             "struct S { vec4 a[40000]; vec4 b[40000]; float f; };\n"
                             "void main() {\n    S s;\n    s.b[2] = vec4(1.0);\n"
                             "    c = s.a[1] + s.b[2];\n}\n"),
              "test/a.frag: a struct of 80001 elements, beyond the limit of 65536");
}

}  // namespace
