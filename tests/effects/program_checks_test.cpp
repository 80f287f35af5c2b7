// Programs that would draw a wrong picture are refused before any pipeline is built: an effect
// that GL would not compile (a uniform redeclared; once a glslang crash), an effect with no
// fragment output, and a baked program (resgen bake, then --assets) whose .reflect disagrees
// with its SPIR-V (taken from another program, or edited, either way round), or whose SPIR-V is not
// valid (an id bound past the limit, a module cut short: SIGSEGV in the driver before).
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <functional>

#include "effects_support.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "\"" << text << "\" lacks \"" << from << "\"";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

class ProgramChecks : public EffectsTest {
  protected:
    // resgen bake --name NAME --frag effect(FRAG) -o DIR/NAME.res
    fs::path bake(const std::string& name, const std::string& frag) const {
        const fs::path archive = workDir() / (name + ".res");
        const fs::path log = workDir() / ("bake_" + name + ".log");
        const int status = run(
            {RESGEN_BIN, "bake", "--name", name, "--frag", effect(frag), "-o", archive.string()},
            {.cwd = workDir(), .log = log});
        EXPECT_EQ(status, 0) << readFile(log);
        return archive;
    }
    // The entry of an archive, as text.
    std::string extract(const fs::path& archive, const std::string& entry) const {
        const fs::path out = workDir() / "extracted";
        fs::remove(out);
        const fs::path log = workDir() / "extract.log";
        const int status = run({RESGEN_BIN, "extract", archive.string(), entry, "-o", out.string()},
                               {.cwd = workDir(), .log = log});
        EXPECT_EQ(status, 0) << readFile(log);
        return readFile(out);
    }
    // An archive of programs/NAME.{vert.spv,frag.spv} of `spirv` and the given .reflect text.
    // `editFragment`, when given, rewrites the fragment stage's SPIR-V bytes.
    fs::path repack(const fs::path& spirv, const std::string& name, const std::string& reflect,
                    const std::function<std::string(std::string)>& editFragment = {}) const {
        const fs::path dir = workDir() / "repack";
        fs::create_directories(dir / "programs");
        for (const std::string stage : {".vert.spv", ".frag.spv"}) {
            std::string bytes = extract(spirv, "programs/" + name + stage);
            if (editFragment && stage == ".frag.spv") bytes = editFragment(std::move(bytes));
            std::ofstream(dir / "programs" / (name + stage), std::ios::binary) << bytes;
        }
        std::ofstream(dir / "programs" / (name + ".reflect"), std::ios::binary) << reflect;
        const fs::path archive = workDir() / (name + "_repacked.res");
        const fs::path log = workDir() / "repack.log";
        const int status = run({RESGEN_BIN, "-o", archive.string(), "-C", dir.string(),
                                "programs/" + name + ".vert.spv", "programs/" + name + ".frag.spv",
                                "programs/" + name + ".reflect"},
                               {.cwd = workDir(), .log = log});
        EXPECT_EQ(status, 0) << readFile(log);
        return archive;
    }
    // pulse.frag baked, its .reflect's `from` replaced by `to`, repacked and run: the archive
    // and the log of the refusal.
    std::pair<fs::path, std::string> refusedPulse(const std::string& from,
                                                  const std::string& to) const {
        const fs::path baked = bake("pulse", "pulse.frag");
        const std::string reflect = extract(baked, "programs/pulse.reflect");
        const fs::path archive = repack(baked, "pulse", replaced(reflect, from, to));
        return {archive, refused(archive, "pulse")};
    }
    // A run of the archive's effect NAME, expected to fail with exit status 1.
    std::string refused(const fs::path& archive, const std::string& name) const {
        const RunResult r =
            runCrystals("refused", {"--assets", archive.string(), "--effects", name});
        EXPECT_EQ(r.status, 1) << r.log;
        EXPECT_FALSE(fs::exists(workDir() / "refused.png"));
        return r.log;
    }
};

TEST_F(ProgramChecks, EffectWithoutOutputIsRefused) {
    const RunResult run = runCrystals("no_output", {"--effect", effect("no_output.frag")});
    EXPECT_EQ(run.status, 1) << run.log;
    EXPECT_CONTAINS(run.log, effect("no_output.frag") + ": effect ");
    EXPECT_CONTAINS(run.log, "declares no fragment output");
}

// fuzz_effect's finding: under the relaxed Vulkan rules glslang dereferenced null on this file
// (SIGSEGV); GL's compile reports the redefinition.
TEST_F(ProgramChecks, RedeclaredUniformIsRefused) {
    const std::string file = std::string(FUZZ_REGRESSIONS_DIR) + "/uniform_redeclared_in_list.frag";
    const RunResult run = runCrystals("redeclared", {"--effect", file});
    EXPECT_EQ(run.status, 1) << run.log;
    EXPECT_CONTAINS(run.log, file + ":6: 'time' : redefinition");
    EXPECT_FALSE(fs::exists(workDir() / "redeclared.png"));
}

TEST_F(ProgramChecks, BakedEffectWithoutOutputIsRefused) {
    const fs::path archive = bake("silent", "no_output.frag");
    const std::string log = refused(archive, "silent");
    EXPECT_CONTAINS(log, archive.string());
    EXPECT_CONTAINS(log, "effect silent declares no fragment output");
}

// The reference: the baked archive as resgen wrote it runs.
TEST_F(ProgramChecks, RepackedArchiveRuns) {
    const fs::path baked = bake("pulse", "pulse.frag");
    const fs::path archive = repack(baked, "pulse", extract(baked, "programs/pulse.reflect"));
    const RunResult r = runCrystals("ok", {"--assets", archive.string(), "--effects", "pulse"});
    EXPECT_EQ(r.status, 0) << r.log;
}

TEST_F(ProgramChecks, ReflectOfAnotherProgramIsRefused) {
    const fs::path pulse = bake("pulse", "pulse.frag");
    const fs::path uniforms = bake("uniforms", "uniforms.frag");
    const fs::path archive = repack(pulse, "pulse", extract(uniforms, "programs/uniforms.reflect"));
    const std::string log = refused(archive, "pulse");
    EXPECT_CONTAINS(log, archive.string());
    EXPECT_CONTAINS(log, "programs/pulse.reflect disagrees with programs/pulse.vert.spv");
    EXPECT_CONTAINS(log, "uniform 'frame': not in the SPIR-V's uniform block");
    EXPECT_CONTAINS(log,
                    "sampler 'screenTexture': in the SPIR-V (binding 1), not in the "
                    "reflection");
}

TEST_F(ProgramChecks, MovedSamplerBindingIsRefused) {
    const auto [archive, log] =
        refusedPulse("sampler screenTexture sampler2D 1\n", "sampler screenTexture sampler2D 2\n");
    EXPECT_CONTAINS(log, archive.string());
    EXPECT_CONTAINS(log, "programs/pulse.reflect disagrees");
    EXPECT_CONTAINS(log,
                    "sampler 'screenTexture': binding 2 in the reflection, set 0 binding 1 in "
                    "the SPIR-V");
}

TEST_F(ProgramChecks, WrongMemberOffsetIsRefused) {
    const auto [archive, log] =
        refusedPulse("uniform time float 0 4 1 0\n", "uniform time float 4 4 1 0\n");
    EXPECT_CONTAINS(log, archive.string());
    EXPECT_CONTAINS(log, "uniform 'time': offset 4 in the reflection, 0 in the SPIR-V");
}

TEST_F(ProgramChecks, WrongBlockSizeIsRefused) {
    const auto [archive, log] = refusedPulse("block 0 16\n", "block 0 32\n");
    EXPECT_CONTAINS(log, "uniform block: size 32 in the reflection, 16 from the SPIR-V's members");
}

// A .reflect that declares no uniform block for modules that use one: accepted before, it drew
// with a layout lacking the block (a crash in lavapipe under --validate).
TEST_F(ProgramChecks, NoBlockForModulesThatUseOneIsRefused) {
    const auto [archive, log] =
        refusedPulse("block 0 16\nuniform time float 0 4 1 0\n", "block 0 0\n");
    EXPECT_CONTAINS(log, archive.string() + ": programs/pulse.reflect disagrees");
    EXPECT_CONTAINS(log,
                    "uniform block: the SPIR-V uses one (set 0 binding 0, members time), the "
                    "reflection declares none");
}

// A uniform of the SPIR-V's block that the .reflect leaves out (its offset and size kept).
TEST_F(ProgramChecks, MemberLeftOutOfTheReflectIsRefused) {
    const fs::path baked = bake("uniforms", "uniforms.frag");
    std::string reflect = extract(baked, "programs/uniforms.reflect");
    const size_t at = reflect.find("uniform time ");
    ASSERT_NE(at, std::string::npos) << reflect;
    reflect.erase(at, reflect.find('\n', at) + 1 - at);
    const fs::path archive = repack(baked, "uniforms", reflect);
    const std::string log = refused(archive, "uniforms");
    EXPECT_CONTAINS(log, "uniform 'time': in the SPIR-V's uniform block (offset ");
    EXPECT_CONTAINS(log, "), not in the reflection");
}

// SPIR-V whose header claims more ids than any module may have: the driver crashed on it.
TEST_F(ProgramChecks, SpirvWithAnIdBoundPastTheLimitIsRefused) {
    const fs::path baked = bake("pulse", "pulse.frag");
    const fs::path archive =
        repack(baked, "pulse", extract(baked, "programs/pulse.reflect"), [](std::string spv) {
            const uint32_t bound = 0xffffffffu;
            std::memcpy(spv.data() + 12, &bound, 4);  // word 3: the id bound
            return spv;
        });
    const std::string log = refused(archive, "pulse");
    EXPECT_CONTAINS(log, archive.string() + ": programs/pulse.frag.spv: not valid SPIR-V");
    EXPECT_CONTAINS(log, "id bound");
}

TEST_F(ProgramChecks, SpirvCutShortIsRefused) {
    const fs::path baked = bake("pulse", "pulse.frag");
    const fs::path archive =
        repack(baked, "pulse", extract(baked, "programs/pulse.reflect"),
               [](std::string spv) { return spv.substr(0, spv.size() / 8 * 4); });
    const std::string log = refused(archive, "pulse");
    EXPECT_CONTAINS(log, archive.string() + ": programs/pulse.frag.spv: not valid SPIR-V");
}

}  // namespace
