// glslbake and resgen bake: one baker (engine/bake), one rule for a program's name
// (res::programNameProblem). Each name below is given to both tools; both accept it or both
// refuse it, as a usage error (exit 2) with the same words.
#include <gtest/gtest.h>

#include "support.hpp"

namespace {

using shader_test::run;
using shader_test::TempDir;

const std::string kBake = GLSLBAKE_EXECUTABLE;
const std::string kResgen = RESGEN_EXECUTABLE;
const std::string kShaders = CRYSTALS_SHADER_SOURCE_DIR;

struct Outcome {
    int exitCode;
    std::string output;
};

Outcome glslbake(const std::string& name, const TempDir& dir) {
    const auto r =
        run({kBake, "--name", name, "--vert", kShaders + "/post/fullscreen.vert", "--frag",
             kShaders + "/post/copy.frag", "--out-dir", (dir.path() / "glslbake").string()});
    return {r.exitCode, r.output};
}

Outcome resgenBake(const std::string& name, const TempDir& dir) {
    const auto r = run({kResgen, "bake", "--name", name, "--frag", kShaders + "/post/copy.frag",
                        "-o", (dir.path() / "out.res").string()});
    return {r.exitCode, r.output};
}

TEST(ProgramNames, BothBakersAcceptTheSameNames) {
    TempDir dir;
    for (const std::string name : {"copy", "my-effect_2", "v1.2", "UPPER", "..", "."}) {
        const Outcome a = glslbake(name, dir);
        const Outcome b = resgenBake(name, dir);
        EXPECT_EQ(a.exitCode, 0) << name << "\n" << a.output;
        EXPECT_EQ(b.exitCode, 0) << name << "\n" << b.output;
    }
}

TEST(ProgramNames, BothBakersRefuseTheSameNamesInTheSameWords) {
    TempDir dir;
    for (const std::string name : {"", "a/b", "/abs", "sp ace", "tab\t", "semi;colon", "ünï",
                                   "a\\b", "star*", "dollar$", "new\nline"}) {
        const Outcome a = glslbake(name, dir);
        const Outcome b = resgenBake(name, dir);
        EXPECT_EQ(a.exitCode, 2) << name << "\n" << a.output;
        EXPECT_EQ(b.exitCode, 2) << name << "\n" << b.output;
        const std::string words =
            "--name: expected letters, digits, '_', '-' or '.', got \"" + name + '"';
        EXPECT_NE(a.output.find(words), std::string::npos) << a.output;
        EXPECT_NE(b.output.find(words), std::string::npos) << b.output;
    }
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "out.res"));
}

}  // namespace
