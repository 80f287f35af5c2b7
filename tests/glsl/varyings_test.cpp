// compileProgram's varyings: matched by name, not by order; an input nobody writes and a type
// mismatch are errors naming both files.
#include <gtest/gtest.h>

#include <set>

#include "test_programs.hpp"

namespace {

using namespace shader_test;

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

}  // namespace
