// The "crystals-reflection 1" text format: round trips and strict rejection.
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
              "crystals-reflection 1\n"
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
    const std::pair<UniformType, const char*> names[] = {
        {UniformType::Float, "float"}, {UniformType::Int, "int"},     {UniformType::UInt, "uint"},
        {UniformType::Bool, "bool"},   {UniformType::Vec2, "vec2"},   {UniformType::Vec3, "vec3"},
        {UniformType::Vec4, "vec4"},   {UniformType::IVec2, "ivec2"}, {UniformType::IVec3, "ivec3"},
        {UniformType::IVec4, "ivec4"}, {UniformType::Mat3, "mat3"},   {UniformType::Mat4, "mat4"},
    };
    for (const auto& [type, name] : names) {
        EXPECT_EQ(glsl::uniformTypeName(type), name);
        glsl::Reflection r;
        r.uniformBlockSize = 64;
        r.uniforms = {{"u", type, 0, 4, 1, 0}};
        EXPECT_EQ(glsl::parseReflection(glsl::serializeReflection(r), "t").uniforms[0].type, type);
    }
    EXPECT_EQ(glsl::samplerKindName(SamplerKind::Sampler2D), "sampler2D");
    EXPECT_EQ(glsl::samplerKindName(SamplerKind::SamplerCube), "samplerCube");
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
        {"wrong header", withLine(1, "crystals-reflection 2\n"), 1, "crystals-reflection 1"},
        {"missing block", withLine(2, ""), 2, "block"},
        {"block field count", withLine(2, "block 0\n"), 2, "fields"},
        {"block size not a number", withLine(2, "block 0 big\n"), 2, "size"},
        {"block size not 16-aligned", withLine(2, "block 0 100\n"), 2, "size"},
        {"negative number", withLine(3, "uniform model mat4 -1 64 1 0\n"), 3, "offset"},
        {"leading zero", withLine(3, "uniform model mat4 00 64 1 0\n"), 3, "offset"},
        {"number overflow", withLine(3, "uniform model mat4 99999999999 64 1 0\n"), 3, "offset"},
        {"unknown type", withLine(4, "uniform normalMatrix mat2 64 48 1 0\n"), 4, "type"},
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
