// SpirvProblem: the checks of a compiled module beyond spirv-val (none for the built-ins, the
// validator's first error named, module size and array bounds).
#include <gtest/gtest.h>

#include <set>

#include "test_programs.hpp"

namespace {

using namespace shader_test;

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
