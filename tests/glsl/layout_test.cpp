// compileProgram's resource layout (glsl/program.hpp) where glslang's per-stage mapping does not
// give it alone: every non-opaque uniform type with its std140 layout, samplers numbered across
// the stages, vertex inputs with and without a location, and the refusals that stay.
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <sstream>

#include "test_programs.hpp"

namespace {

using namespace shader_test;

// Each match of `pattern` in `text`: its groups.
std::vector<std::vector<std::string>> matches(const std::string& text, const std::string& pattern) {
    const std::regex re(pattern);
    std::vector<std::vector<std::string>> out;
    for (std::sregex_iterator it(text.begin(), text.end(), re); it != std::sregex_iterator();
         ++it) {
        out.emplace_back();
        for (size_t i = 1; i < it->size(); ++i) out.back().push_back((*it)[i].str());
    }
    return out;
}

// From a disassembly: the ArrayStride of each array member of the struct named `structName`, by
// member name (glslang names the block's type and each member, and decorates each array type).
std::map<std::string, uint32_t> memberArrayStrides(const std::string& text,
                                                   const std::string& structName) {
    const auto named = matches(text, "OpName (%\\d+) \"" + structName + "\"");
    if (named.size() != 1) return {};
    const std::string block = named[0][0];
    std::map<std::string, uint32_t> strides, out;
    for (const auto& m : matches(text, "OpDecorate (%\\d+) ArrayStride (\\d+)"))
        strides[m[0]] = static_cast<uint32_t>(std::stoul(m[1]));
    std::map<size_t, std::string> memberNames;
    for (const auto& m : matches(text, "OpMemberName " + block + " (\\d+) \"(\\w+)\""))
        memberNames[std::stoul(m[0])] = m[1];
    const auto types = matches(text, block + " = OpTypeStruct((?: %\\d+)+)");
    if (types.size() != 1) return {};
    std::istringstream members(types[0][0]);
    std::string id;
    for (size_t i = 0; members >> id; ++i)
        if (strides.count(id)) out[memberNames[i]] = strides[id];
    return out;
}

// Each non-opaque type GLSL 3.30 has, at the offset and with the size and stride std140 gives
// it (computed by hand below), the same as the SPIR-V's Offset and ArrayStride decorations.
TEST(Uniforms, EveryNonOpaqueTypeIsInTheBlockWithItsStd140Layout) {
    const std::string frag = R"(#version 330 core
uniform mat2 m2;
uniform mat2x3 m23;
uniform mat2x4 m24;
uniform mat3x2 m32;
uniform mat3x4 m34;
uniform mat4x2 m42;
uniform mat4x3 m43;
uniform bvec2 b2;
uniform bvec3 b3;
uniform bvec4 b4;
uniform uvec2 u2;
uniform uvec3 u3;
uniform uvec4 u4;
uniform mat2 m2a[3];
uniform bvec3 b3a[2];
uniform uvec2 u2a[2];
uniform mat4x3 m43a[2];
uniform float f;
out vec4 o;
void main() {
    o = vec4(m2[0], m23[1].xy) + m24[1] + vec4(m32[2], m34[0].zw) + vec4(m42[3], m43[2].xy)
        + vec4(b2.x, b3.y, b4.w, 0.0) + vec4(u2.x, u3.y, u4.z, 0.0)
        + vec4(m2a[2][1], float(b3a[1].z), float(u2a[1].y)) + vec4(m43a[1][3], f);
}
)";
    const glsl::Program p = compile(kPassVert, frag);
    struct Expected {
        const char* name;
        UniformType type;
        uint32_t offset, size, count, stride;
    };
    using T = UniformType;
    const Expected expected[] = {
        {"m2", T::Mat2, 0, 32, 1, 0},         {"m23", T::Mat2x3, 32, 32, 1, 0},
        {"m24", T::Mat2x4, 64, 32, 1, 0},     {"m32", T::Mat3x2, 96, 48, 1, 0},
        {"m34", T::Mat3x4, 144, 48, 1, 0},    {"m42", T::Mat4x2, 192, 64, 1, 0},
        {"m43", T::Mat4x3, 256, 64, 1, 0},    {"b2", T::BVec2, 320, 8, 1, 0},
        {"b3", T::BVec3, 336, 12, 1, 0},      {"b4", T::BVec4, 352, 16, 1, 0},
        {"u2", T::UVec2, 368, 8, 1, 0},       {"u3", T::UVec3, 384, 12, 1, 0},
        {"u4", T::UVec4, 400, 16, 1, 0},      {"m2a", T::Mat2, 416, 96, 3, 32},
        {"b3a", T::BVec3, 512, 32, 2, 16},    {"u2a", T::UVec2, 544, 32, 2, 16},
        {"m43a", T::Mat4x3, 576, 128, 2, 64}, {"f", T::Float, 704, 4, 1, 0},
    };
    const glsl::Reflection& r = p.reflection;
    ASSERT_EQ(r.uniforms.size(), std::size(expected));
    const std::string text = disassemble(p.fragmentSpirv);
    const auto offsets = blockOffsets(text, "CrystalsUniforms");
    const auto strides = memberArrayStrides(text, "CrystalsUniforms");
    EXPECT_EQ(strides.size(), 4u);
    for (const Expected& e : expected) {
        const glsl::Uniform* u = r.findUniform(e.name);
        ASSERT_NE(u, nullptr) << e.name;
        EXPECT_EQ(u->type, e.type) << e.name;
        EXPECT_EQ(u->offset, e.offset) << e.name;
        EXPECT_EQ(offsets.at(e.name), e.offset) << e.name;
        EXPECT_EQ(u->size, e.size) << e.name;
        EXPECT_EQ(u->arrayCount, e.count) << e.name;
        EXPECT_EQ(u->arrayStride, e.stride) << e.name;
        if (e.stride != 0) {
            EXPECT_EQ(strides.at(e.name), e.stride) << e.name;
        }
    }
    EXPECT_EQ(r.uniformBlockSize, 720u);  // 708 rounded up to 16
    EXPECT_EQ(validateSpirv(p.fragmentSpirv), "");
    EXPECT_TRUE(glsl::reflectionMismatches(r, p.vertexSpirv, p.fragmentSpirv).empty());
    // And through the text format.
    EXPECT_EQ(glsl::parseReflection(glsl::serializeReflection(r), "t"), r);
}

TEST(Uniforms, MatricesAndBoolVectorsOfTheVertexStage) {
    const std::string vert = R"(#version 330 core
layout(location = 0) in vec2 position;
uniform mat3x2 warp;
uniform bvec2 flip;
void main() {
    vec2 p = warp * vec3(position, 1.0);
    gl_Position = vec4(flip.x ? -p.x : p.x, flip.y ? -p.y : p.y, 0.0, 1.0);
}
)";
    const glsl::Program p = compile(vert, kColour);
    ASSERT_NE(p.reflection.findUniform("warp"), nullptr);
    EXPECT_EQ(p.reflection.findUniform("warp")->type, UniformType::Mat3x2);
    EXPECT_EQ(p.reflection.findUniform("warp")->size, 48u);
    ASSERT_NE(p.reflection.findUniform("flip"), nullptr);
    EXPECT_EQ(p.reflection.findUniform("flip")->type, UniformType::BVec2);
    EXPECT_EQ(p.reflection.findUniform("flip")->offset, 48u);
    EXPECT_EQ(p.reflection.uniformBlockSize, 64u);
    EXPECT_EQ(validateSpirv(p.vertexSpirv), "");
}

// The refusals that stay: what the engine has no place for (a user block, a struct, a sampler
// it cannot bind) and what Vulkan needs a device feature for (doubles).
TEST(Uniforms, TheRefusalsThatStay) {
    const std::pair<const char*, const char*> cases[] = {
        {"#extension GL_ARB_gpu_shader_fp64 : enable\nout vec4 c;\nuniform double d;\n"
         "void main() { c = vec4(float(d)); }\n",
         "test/a.frag: uniform 'd': type double is not supported"},
        {"out vec4 c;\nstruct S { float a; vec2 b; };\nuniform S s[2];\n"
         "void main() { c = vec4(s[1].a + s[0].b.x); }\n",
         "test/a.frag: uniform 's[0].a': struct uniforms are not supported"},
        {"out vec4 c;\nuniform isampler2D s;\nvoid main() { c = vec4(texture(s, vec2(0.0))); }\n",
         "test/a.frag: sampler 's': type isampler2D is not supported (sampler2D and samplerCube "
         "are)"},
        {"out vec4 c;\nuniform sampler2DArray s;\n"
         "void main() { c = texture(s, vec3(0.0)); }\n",
         "test/a.frag: sampler 's': type sampler2DArray is not supported (sampler2D and "
         "samplerCube are)"},
    };
    for (const auto& [body, expected] : cases) {
        const std::string error =
            compileErrorOf(kPassVert, std::string("#version 330 core\n") + body);
        EXPECT_EQ(error.rfind(expected, 0), 0u) << error;
    }
}

TEST(Varyings, MatricesArraysAndBlocksMatchedByName) {
    const std::string vert = R"(#version 330 core
layout(location = 0) in vec3 position;
out mat3 basis;
flat out int id;
out float arr[3];
out Data { vec3 n; } d;
out vec4 last;
void main() {
    basis = mat3(1.0); id = 3; arr[0] = 1.0; arr[1] = 2.0; arr[2] = 3.0; d.n = position;
    last = vec4(position, 1.0); gl_Position = last;
}
)";
    const std::string frag = R"(#version 330 core
in vec4 last;
in Data { vec3 n; } d;
in float arr[3];
flat in int id;
in mat3 basis;
out vec4 o;
void main() { o = last + vec4(basis[0] + d.n, arr[2] + float(id)); }
)";
    const glsl::Program p = compile(vert, frag);
    const auto vs = decorations(disassemble(p.vertexSpirv), "Location");
    const auto fs = decorations(disassemble(p.fragmentSpirv), "Location");
    // Each takes as many locations as it has columns or elements, in declaration order.
    const std::map<std::string, uint32_t> expected{
        {"basis", 0}, {"id", 3}, {"arr", 4}, {"d", 7}, {"last", 8}};
    for (const auto& [name, location] : expected) {
        EXPECT_EQ(vs.at(name), location) << name;
        EXPECT_EQ(fs.at(name), location) << name;
    }
    EXPECT_EQ(validateSpirv(p.vertexSpirv), "");
    EXPECT_EQ(validateSpirv(p.fragmentSpirv), "");
}

}  // namespace
