// What the draws cannot feed is refused before any pipeline, naming the file, the input and
// what the engine provides: an effect's vertex stage that takes an input (the chain draws from
// gl_VertexID alone; it drew transparent black, exit 0), baked by resgen bake, loaded from an
// --assets archive or compiled from --shader-dir; a scene program's integer vertex input (the
// meshes hold floats).
#include <gtest/gtest.h>

#include <fstream>

#include "effects_support.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

constexpr const char* kNotFed =
    "vertex input 'corner' (vec2, location 0) is not fed: the engine draws an effect as one "
    "full-screen triangle with no vertex attributes, only gl_VertexID";

class VertexStage : public EffectsTest {
  protected:
    // An archive holding programs/NAME.* compiled by glslbake (which, like the build, checks
    // nothing of the engine's), packed by resgen.
    fs::path archive(const std::string& name, const std::string& vert,
                     const std::string& frag) const {
        const fs::path dir = workDir() / "packed";
        fs::create_directories(dir / "programs");
        const fs::path log = workDir() / "glslbake.log";
        EXPECT_EQ(run({GLSLBAKE_BIN, "--name", name, "--vert", vert, "--frag", frag, "--out-dir",
                       (dir / "programs").string()},
                      {.cwd = workDir(), .log = log}),
                  0)
            << readFile(log);
        const fs::path out = workDir() / (name + ".res");
        EXPECT_EQ(run({RESGEN_BIN, "-o", out.string(), "-C", dir.string(),
                       "programs/" + name + ".vert.spv", "programs/" + name + ".frag.spv",
                       "programs/" + name + ".reflect"},
                      {.cwd = workDir(), .log = log}),
                  0)
            << readFile(log);
        return out;
    }
    // A copy of the engine's shaders/ with `file` replaced by `text`.
    fs::path shaderDir(const std::string& file, const std::string& text) const {
        const fs::path dir = workDir() / "shaders";
        fs::copy(CRYSTALS_SHADERS, dir, fs::copy_options::recursive);
        std::ofstream(dir / file, std::ios::binary | std::ios::trunc) << text;
        return dir;
    }
    void expectRefused(const std::vector<std::string>& args, const std::string& part) const {
        const RunResult r = runCrystals("refused", args);
        EXPECT_EQ(r.status, 1) << r.log;
        EXPECT_CONTAINS(r.log, part);
        EXPECT_FALSE(fs::exists(workDir() / "refused.png"));
    }
};

TEST_F(VertexStage, BakeRefusesAVertexStageWithAnInput) {
    const fs::path out = workDir() / "attr.res";
    const fs::path log = workDir() / "bake.log";
    const int status = run({RESGEN_BIN, "bake", "--name", "attr", "--frag", effect("sepia.frag"),
                            "--vert", effect("attribute.vert"), "-o", out.string()},
                           {.cwd = workDir(), .log = log});
    EXPECT_EQ(status, 1) << readFile(log);
    EXPECT_CONTAINS(readFile(log), effect("attribute.vert") + ": " + kNotFed);
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(VertexStage, ArchivedEffectWithAVertexInputIsRefused) {
    const fs::path res = archive("attr", effect("attribute.vert"), effect("sepia.frag"));
    expectRefused({"--assets", res.string(), "--effects", "attr"},
                  res.string() + ": programs/attr.vert.spv: " + kNotFed);
}

TEST_F(VertexStage, ArchivedBuiltinReplacementWithAVertexInputIsRefused) {
    const fs::path res = archive("invert", effect("attribute.vert"), effect("sepia.frag"));
    expectRefused({"--assets", res.string(), "--effects", "invert"},
                  res.string() + ": programs/invert.vert.spv: " + kNotFed);
}

TEST_F(VertexStage, ShaderDirVertexStageWithAnInputIsRefused) {
    const fs::path dir = shaderDir("post/fullscreen.vert", readFile(effect("attribute.vert")));
    expectRefused({"--shader-dir", dir.string(), "--effects", "copy"},
                  (dir / "post/fullscreen.vert").string() + ": " + kNotFed);
    expectRefused({"--shader-dir", dir.string(), "--effect", effect("sepia.frag")},
                  (dir / "post/fullscreen.vert").string() + ": " + kNotFed);
}

TEST_F(VertexStage, SceneProgramWithAnIntegerInputIsRefused) {
    std::string vert = readFile(std::string(CRYSTALS_SHADERS) + "/scene/crystal.vert");
    const std::string from = "in vec3 position;", to = "in ivec3 position;";
    ASSERT_NE(vert.find(from), std::string::npos);
    vert.replace(vert.find(from), from.size(), to);
    const fs::path dir = shaderDir("scene/crystal.vert", vert);
    expectRefused({"--shader-dir", dir.string(), "--effects", "none"},
                  "program crystal: vertex input position is declared as ivec3; the mesh "
                  "provides floats: vec3 position, vec2 texCoord, vec3 normal");
}

}  // namespace
