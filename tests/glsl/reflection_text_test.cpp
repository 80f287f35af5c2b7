// The "crystals-reflection 2" text format: round trips, version 1 read, strict rejection.
#include <gtest/gtest.h>

#include "glsl/program.hpp"
#include "support.hpp"

namespace {

using glsl::SamplerKind;
using glsl::UniformType;

glsl::Reflection sample() {
    glsl::Reflection r;
    r.uniformBlockBinding = 0;
    r.uniformBlockSize = 160;
    r.uniforms = {
        {"model", UniformType::Mat4, 0, 64, 1, 0},
        {"normalMatrix", UniformType::Mat3, 64, 48, 1, 0},
        {"weights", UniformType::Float, 112, 32, 2, 16},
        {"light.colour", UniformType::Vec3, 144, 12, 1, 0},
        {"enabled", UniformType::Bool, 156, 4, 1, 0},
    };
    r.samplers = {{"skybox", SamplerKind::SamplerCube, 1},
                  {"screenTexture", SamplerKind::Sampler2D, 2}};
    r.vertexInputs = {{"position", 0, UniformType::Vec3}, {"uv", 1, UniformType::Vec2}};
    r.fragmentOutputs = 1;
    return r;
}

TEST(ReflectionText, DocumentedFormat) {
    const std::string text = glsl::serializeReflection(sample());
    EXPECT_EQ(text,
              "crystals-reflection 2\n"
              "block 0 160\n"
              "uniform model mat4 0 64 1 0\n"
              "uniform normalMatrix mat3 64 48 1 0\n"
              "uniform weights float 112 32 2 16\n"
              "uniform light.colour vec3 144 12 1 0\n"
              "uniform enabled bool 156 4 1 0\n"
              "sampler skybox samplerCube 1\n"
              "sampler screenTexture sampler2D 2\n"
              "input position 0 vec3\n"
              "input uv 1 vec2\n"
              "outputs 1\n"
              "end\n");
}

TEST(ReflectionText, RoundTrip) {
    const glsl::Reflection r = sample();
    EXPECT_EQ(glsl::parseReflection(glsl::serializeReflection(r), "sample"), r);
    const glsl::Reflection empty;
    EXPECT_EQ(glsl::parseReflection(glsl::serializeReflection(empty), "empty"), empty);
}

TEST(ReflectionText, RoundTripOfTheBuiltinPrograms) {
    const std::pair<const char*, const char*> programs[] = {
        {"scene/crystal.vert", "scene/crystal.frag"}, {"scene/skybox.vert", "scene/skybox.frag"},
        {"post/fullscreen.vert", "post/copy.frag"},   {"post/fullscreen.vert", "post/invert.frag"},
        {"post/fullscreen.vert", "post/blur.frag"},
    };
    for (const auto& [vert, frag] : programs) {
        const glsl::Reflection r =
            glsl::compileProgram(shader_test::builtinSource(vert), shader_test::builtinSource(frag))
                .reflection;
        const std::string text = glsl::serializeReflection(r);
        EXPECT_EQ(glsl::parseReflection(text, frag), r) << text;
        EXPECT_EQ(glsl::serializeReflection(glsl::parseReflection(text, frag)), text);
    }
}

TEST(ReflectionText, TypeNames) {
    using T = UniformType;
    const std::pair<UniformType, const char*> names[] = {
        {T::Float, "float"},   {T::Int, "int"},       {T::UInt, "uint"},     {T::Bool, "bool"},
        {T::Vec2, "vec2"},     {T::Vec3, "vec3"},     {T::Vec4, "vec4"},     {T::IVec2, "ivec2"},
        {T::IVec3, "ivec3"},   {T::IVec4, "ivec4"},   {T::Mat3, "mat3"},     {T::Mat4, "mat4"},
        {T::UVec2, "uvec2"},   {T::UVec3, "uvec3"},   {T::UVec4, "uvec4"},   {T::BVec2, "bvec2"},
        {T::BVec3, "bvec3"},   {T::BVec4, "bvec4"},   {T::Mat2, "mat2"},     {T::Mat2x3, "mat2x3"},
        {T::Mat2x4, "mat2x4"}, {T::Mat3x2, "mat3x2"}, {T::Mat3x4, "mat3x4"}, {T::Mat4x2, "mat4x2"},
        {T::Mat4x3, "mat4x3"},
    };
    for (const auto& [type, name] : names) {
        EXPECT_EQ(glsl::uniformTypeName(type), name);
        EXPECT_EQ(glsl::uniformTypeNamed(name), type);
        glsl::Reflection r;
        r.uniformBlockSize = 64;
        r.uniforms = {{"u", type, 0, 4, 1, 0}};
        EXPECT_EQ(glsl::parseReflection(glsl::serializeReflection(r), "t").uniforms[0].type, type);
    }
    EXPECT_EQ(glsl::uniformTypeNamed("mat2x2"), std::nullopt);  // GLSL's other name: not ours
    EXPECT_EQ(glsl::samplerKindName(SamplerKind::Sampler2D), "sampler2D");
    EXPECT_EQ(glsl::samplerKindName(SamplerKind::SamplerCube), "samplerCube");
}

// Archives baked before version 2 still load: version 1 is version 2 with the first 12 types.
TEST(ReflectionText, Version1IsReadWithItsOwnTypes) {
    std::string v1 = glsl::serializeReflection(sample());
    v1.replace(0, std::string("crystals-reflection 2").size(), "crystals-reflection 1");
    EXPECT_EQ(glsl::parseReflection(v1, "old.reflect"), sample());
    const size_t at = v1.find("uniform normalMatrix mat3");
    v1.replace(at, std::string("uniform normalMatrix mat3").size(), "uniform normalMatrix mat2");
    try {
        glsl::parseReflection(v1, "old.reflect");
        ADD_FAILURE() << "a version 2 type accepted in version 1";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "old.reflect:4: field 'type': unknown type 'mat2' in version 1");
    }
}

struct Malformed {
    const char* what;
    std::string text;
    int line;
    const char* mentions;
};

const std::string kGood = glsl::serializeReflection(sample());

// kGood with line `line` (1-based) replaced by `replacement` (no newline added).
std::string withLine(int line, const std::string& replacement) {
    std::string out;
    int n = 1;
    size_t start = 0;
    while (start < kGood.size()) {
        const size_t end = kGood.find('\n', start);
        out += n == line ? replacement : kGood.substr(start, end - start + 1);
        start = end + 1;
        ++n;
    }
    return out;
}

TEST(ReflectionText, RejectsMalformedInputNamingLabelAndLine) {
    const Malformed cases[] = {
        {"empty", "", 1, "empty"},
        {"wrong header", withLine(1, "crystals-reflection 3\n"), 1, "crystals-reflection 2"},
        {"missing block", withLine(2, ""), 2, "block"},
        {"block field count", withLine(2, "block 0\n"), 2, "fields"},
        {"block size not a number", withLine(2, "block 0 big\n"), 2, "size"},
        {"block size not 16-aligned", withLine(2, "block 0 100\n"), 2, "size"},
        {"negative number", withLine(3, "uniform model mat4 -1 64 1 0\n"), 3, "offset"},
        {"leading zero", withLine(3, "uniform model mat4 00 64 1 0\n"), 3, "offset"},
        {"number overflow", withLine(3, "uniform model mat4 99999999999 64 1 0\n"), 3, "offset"},
        {"unknown type", withLine(4, "uniform normalMatrix dmat3 64 48 1 0\n"), 4, "type"},
        {"extra field", withLine(3, "uniform model mat4 0 64 1 0 7\n"), 3, "fields"},
        {"double space", withLine(3, "uniform model  mat4 0 64 1 0\n"), 3, "field"},
        {"trailing space", withLine(3, "uniform model mat4 0 64 1 0 \n"), 3, "field"},
        {"bad name", withLine(3, "uniform 9model mat4 0 64 1 0\n"), 3, "name"},
        {"duplicate name", withLine(4, "uniform model mat3 64 48 1 0\n"), 4, "duplicate"},
        {"past the block", withLine(7, "uniform enabled bool 158 4 1 0\n"), 7, "block"},
        {"overlap", withLine(4, "uniform normalMatrix mat3 60 48 1 0\n"), 4, "overlaps"},
        {"zero array count", withLine(5, "uniform weights float 112 32 0 16\n"), 5, "array_count"},
        {"unknown sampler kind", withLine(8, "sampler skybox sampler3D 1\n"), 8, "kind"},
        {"sampler on the block binding", withLine(8, "sampler skybox samplerCube 0\n"), 8,
         "binding"},
        {"duplicate sampler binding", withLine(9, "sampler screenTexture sampler2D 1\n"), 9,
         "binding"},
        {"duplicate input location", withLine(11, "input uv 0 vec2\n"), 11, "location"},
        {"unknown line", withLine(11, "varying uv 1 vec2\n"), 11, "varying"},
        {"line after outputs", withLine(13, "input extra 5 vec4\nend\n"), 13, "end"},
        {"missing end", withLine(13, ""), 13, "end"},
        {"text after end", kGood + "junk\n", 14, "after"},
        {"no final newline", kGood.substr(0, kGood.size() - 1), 13, "newline"},
        {"CRLF", withLine(2, "block 0 160\r\n"), 2, "size"},
    };
    for (const Malformed& c : cases) {
        try {
            glsl::parseReflection(c.text, "programs/x.reflect");
            ADD_FAILURE() << c.what << ": accepted";
        } catch (const std::runtime_error& e) {
            const std::string message = e.what();
            const std::string prefix = "programs/x.reflect:" + std::to_string(c.line) + ": ";
            EXPECT_EQ(message.rfind(prefix, 0), 0u) << c.what << ": " << message;
            EXPECT_NE(message.find(c.mentions), std::string::npos) << c.what << ": " << message;
        }
    }
}

}  // namespace
