// glslbake: outputs and exit codes.
#include <gtest/gtest.h>

#include "glsl/program.hpp"
#include "support.hpp"

namespace {

using shader_test::run;
using shader_test::TempDir;

const std::string kBake = GLSLBAKE_EXECUTABLE;
const std::string kShaders = CRYSTALS_SHADER_SOURCE_DIR;

std::vector<std::string> bake(const std::string& name, const std::string& vert,
                              const std::string& frag, const std::string& outDir) {
    return {kBake, "--name", name, "--vert", vert, "--frag", frag, "--out-dir", outDir};
}

TEST(Glslbake, WritesTheThreeFiles) {
    TempDir dir;
    const auto out = dir.path() / "nested" / "programs";
    const auto r = run(bake("crystal", kShaders + "/scene/crystal.vert",
                            kShaders + "/scene/crystal.frag", out.string()));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output, "");
    for (const char* stage : {"crystal.vert.spv", "crystal.frag.spv"}) {
        const auto spirv = shader_test::readSpirv(out / stage);
        EXPECT_EQ(shader_test::validateSpirv(spirv), "") << stage;
    }
    const std::string text = shader_test::readText(out / "crystal.reflect");
    EXPECT_EQ(text.rfind("crystals-reflection 2\n", 0), 0u);
    const glsl::Reflection reflection = glsl::parseReflection(text, "crystal.reflect");
    EXPECT_NE(reflection.findUniform("normalMatrix"), nullptr);
    EXPECT_NE(reflection.findSampler("skybox"), nullptr);
    // Nothing else is left behind (no temporary files).
    size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(out)) {
        (void)entry;
        ++files;
    }
    EXPECT_EQ(files, 3u);
}

TEST(Glslbake, SameOutputAsTheLibrary) {
    TempDir dir;
    const auto r = run(bake("blur", kShaders + "/post/fullscreen.vert",
                            kShaders + "/post/blur.frag", dir.path().string()));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const glsl::Program p = glsl::compileProgram(
        {kShaders + "/post/fullscreen.vert",
         shader_test::readText(kShaders + "/post/fullscreen.vert")},
        {kShaders + "/post/blur.frag", shader_test::readText(kShaders + "/post/blur.frag")});
    EXPECT_EQ(shader_test::readSpirv(dir.path() / "blur.vert.spv"), p.vertexSpirv);
    EXPECT_EQ(shader_test::readSpirv(dir.path() / "blur.frag.spv"), p.fragmentSpirv);
    EXPECT_EQ(shader_test::readText(dir.path() / "blur.reflect"),
              glsl::serializeReflection(p.reflection));
}

TEST(Glslbake, CompileErrorExitsOneWithFileAndLine) {
    TempDir dir;
    const auto frag = dir.path() / "broken.frag";
    shader_test::writeText(frag, "#version 330 core\nout vec4 c;\n\n\nvoid main() { c = nope; }\n");
    const auto out = dir.path() / "out";
    const auto r =
        run(bake("broken", kShaders + "/post/fullscreen.vert", frag.string(), out.string()));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find(frag.string() + ":5: 'nope' : undeclared identifier"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(std::filesystem::exists(out / "broken.frag.spv"));
    EXPECT_FALSE(std::filesystem::exists(out / "broken.reflect"));
}

TEST(Glslbake, MissingInputExitsOne) {
    TempDir dir;
    const auto r = run(bake("x", (dir.path() / "none.vert").string(), kShaders + "/post/copy.frag",
                            dir.path().string()));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("none.vert"), std::string::npos) << r.output;
}

TEST(Glslbake, UsageErrorsExitTwo) {
    const std::string vert = kShaders + "/post/fullscreen.vert";
    const std::string frag = kShaders + "/post/copy.frag";
    const std::vector<std::string> cases[] = {
        {},
        {"--name", "copy", "--vert", vert, "--frag", frag},               // no --out-dir
        {"--name", "copy", "--vert", vert, "--frag", frag, "--out-dir"},  // no value
        {"--name", "copy", "--vert", vert, "--frag", frag, "--out-dir", "/tmp", "--bogus"},
        {"--name", "copy", "--name", "again", "--vert", vert, "--frag", frag, "--out-dir", "/tmp"},
        {"--name", "a/b", "--vert", vert, "--frag", frag, "--out-dir", "/tmp"},
    };
    for (std::vector<std::string> args : cases) {
        args.insert(args.begin(), kBake);
        const auto r = run(args);
        EXPECT_EQ(r.exitCode, 2) << testing::PrintToString(args) << "\n" << r.output;
        EXPECT_NE(r.output.find("usage: glslbake"), std::string::npos) << r.output;
    }
}

// The files the build baked into archive/programs: every module valid, every reflection
// parseable and identical to what the library gives for the sources.
TEST(BakedPrograms, AreValid) {
    std::vector<std::string> files;
    std::string list = CRYSTALS_PROGRAM_FILES;
    for (size_t start = 0; start <= list.size();) {
        const size_t comma = std::min(list.find(',', start), list.size());
        files.push_back(list.substr(start, comma - start));
        start = comma + 1;
    }
    EXPECT_EQ(files.size(), 18u);  // 6 programs x (vert, frag, reflect)
    const std::filesystem::path archive = CRYSTALS_ARCHIVE_DIR;
    size_t modules = 0, reflections = 0;
    for (const std::string& f : files) {
        EXPECT_EQ(f.rfind("programs/", 0), 0u) << f;
        const auto path = archive / f;
        ASSERT_TRUE(std::filesystem::exists(path)) << path;
        if (path.extension() == ".spv") {
            EXPECT_EQ(shader_test::validateSpirv(shader_test::readSpirv(path)), "") << f;
            ++modules;
        } else {
            ASSERT_EQ(path.extension(), ".reflect");
            EXPECT_NO_THROW(glsl::parseReflection(shader_test::readText(path), f)) << f;
            ++reflections;
        }
    }
    EXPECT_EQ(modules, 12u);
    EXPECT_EQ(reflections, 6u);

    const glsl::Program crystal =
        glsl::compileProgram(shader_test::builtinSource("scene/crystal.vert"),
                             shader_test::builtinSource("scene/crystal.frag"));
    EXPECT_EQ(shader_test::readText(archive / "programs/crystal.reflect"),
              glsl::serializeReflection(crystal.reflection));
    EXPECT_EQ(shader_test::readSpirv(archive / "programs/crystal.frag.spv"), crystal.fragmentSpirv);
}

TEST(Glslbake, Help) {
    const auto r = run({kBake, "--help"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.output.find("usage: glslbake --name NAME --vert FILE --frag FILE --out-dir DIR"),
              std::string::npos)
        << r.output;
}

}  // namespace
