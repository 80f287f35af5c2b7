// compileProgram's errors: each names its file and line, one message per line (syntax,
// undeclared names, missing main, unsupported declarations, conflicting uniforms), and a
// macro bomb refused before preprocessing.
#include <gtest/gtest.h>

#include <set>

#include "test_programs.hpp"

namespace {

using namespace shader_test;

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

}  // namespace
