// The programs the compiler tests (glsl_*_test) build: the built-in ones by name, and small
// sources of their own under the paths test/a.vert and test/a.frag.
#pragma once

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "glsl/program.hpp"
#include "support.hpp"

namespace shader_test {

using glsl::CompileError;
using glsl::SamplerKind;
using glsl::UniformType;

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

inline glsl::Program compileBuiltin(const std::string& name) {
    for (const BuiltinProgram& p : kBuiltins)
        if (name == p.name)
            return glsl::compileProgram(builtinSource(p.vert), builtinSource(p.frag));
    throw std::runtime_error("no built-in program " + name);
}

inline glsl::Program compile(const std::string& vert, const std::string& frag) {
    return glsl::compileProgram({"test/a.vert", vert}, {"test/a.frag", frag});
}

// The compile error's message, or "" when it compiles.
inline std::string compileErrorOf(const std::string& vert, const std::string& frag) {
    try {
        compile(vert, frag);
    } catch (const CompileError& e) {
        return e.what();
    }
    return "";
}

// One message per line, each starting with one of the test paths.
inline void expectOneMessagePerLine(const std::string& error) {
    std::istringstream lines(error);
    std::string l;
    while (std::getline(lines, l)) EXPECT_EQ(l.rfind("test/a.", 0), 0u) << l;
}

const char* const kPassVert = R"(#version 330 core
layout(location = 0) in vec3 position;
void main() { gl_Position = vec4(position, 1.0); }
)";

// A fragment stage that writes one colour.
const char* const kColour = "#version 330 core\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n";

const char* const kFullscreenVert = R"(#version 330 core
out vec2 TexCoords;
void main() {
    vec2 pos = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID >> 1) * 4 - 1));
    TexCoords = (pos + 1.0) / 2.0;
    gl_Position = vec4(pos, 0.0, 1.0);
}
)";

// EXPECTs the reflection has the uniform `name`, not an array, with this type, offset and size.
inline void expectUniform(const glsl::Reflection& r, const char* name, UniformType type,
                          uint32_t offset, uint32_t size) {
    const glsl::Uniform* u = r.findUniform(name);
    ASSERT_NE(u, nullptr) << name;
    EXPECT_EQ(u->type, type) << name;
    EXPECT_EQ(u->offset, offset) << name;
    EXPECT_EQ(u->size, size) << name;
    EXPECT_EQ(u->arrayCount, 1u) << name;
    EXPECT_EQ(u->arrayStride, 0u) << name;
}

}  // namespace shader_test
