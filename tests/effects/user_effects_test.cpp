// User effects in the GL 3.3 dialect (--effect FILE), compiled at run time, against CPU
// references computed from the --effects none render of the same frame; GL conventions
// (gl_FragCoord origin, derivatives, depth, facing), the engine's uniforms, depthTexture, the
// error messages, and baked effects (resgen bake + --assets).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "effects_support.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

// The --effects none render is made once, in a folder of the suite's.
class UserEffects : public EffectsTest {
  protected:
    static void SetUpTestSuite() {
        suiteDir_ = new TempDir;
        plain_ =
            new Image(crystals::test::render(suiteDir_->path(), "plain", {"--effects", "none"}));
    }
    static void TearDownTestSuite() {
        delete plain_;
        delete suiteDir_;
    }
    static const Image& plain() { return *plain_; }
    static TempDir* suiteDir_;
    static Image* plain_;
};
TempDir* UserEffects::suiteDir_ = nullptr;
Image* UserEffects::plain_ = nullptr;

class UserEffectErrors : public EffectsTest {
  protected:
    // A run named `name` of --effect FILE (in tests/effects/shaders) fails, its log holding
    // each of `parts`.
    void expectEffectRefused(const std::string& name, const std::string& file,
                             const std::vector<std::string>& parts) const {
        const RunResult run = runCrystals(name, {"--effect", effect(file)});
        EXPECT_NE(run.status, 0);
        for (const std::string& part : parts) EXPECT_CONTAINS(run.log, part);
    }
};

void sepia(double* c, uint32_t, uint32_t) {
    const double r = c[0], g = c[1], b = c[2];
    c[0] = 0.393 * r + 0.769 * g + 0.189 * b;
    c[1] = 0.349 * r + 0.686 * g + 0.168 * b;
    c[2] = 0.272 * r + 0.534 * g + 0.131 * b;
}

TEST_F(UserEffects, SepiaIsAFixedMatrixOnEachPixel) {
    const Image expected = mapPixels(plain(), sepia);
    expectMatch(render("sepia", {"--effect", effect("sepia.frag")}), expected, "sepia");
    // The reference can fail: sepia changes the picture.
    EXPECT_FALSE(compareImages(expected, plain(), kGoldenTolerance).passed);
}

TEST_F(UserEffects, VignetteFromGlFragCoordHasItsOriginAtTheBottom) {
    const double w = plain().width, h = plain().height;
    const Image expected = mapPixels(plain(), [&](double* c, uint32_t x, uint32_t yUp) {
        const double px = (x + 0.5) / w, py = (yUp + 0.5) / h;
        const double d = std::hypot(px - 0.5, py - 0.5);
        const double shade = std::clamp(1.0 - 1.2 * d, 0.0, 1.0) * (0.25 + 0.75 * py);
        for (int i = 0; i < 3; ++i) c[i] *= shade;
    });
    expectMatch(render("vignette", {"--effect", effect("vignette.frag")}), expected, "vignette");
}

TEST_F(UserEffects, RowsArePaintedByGlFragCoordFromTheBottom) {
    const Image image = render("rows", {"--effect", effect("rows.frag")});
    ASSERT_EQ(image.width, 160u);
    ASSERT_EQ(image.height, 90u);
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; x += 7) {
            const uint8_t* p = pixel(image, x, y);
            const uint32_t fromBottom = image.height - 1 - y;  // PNG rows run top-down
            ASSERT_EQ(p[0], fromBottom) << "gl_FragCoord.y of PNG row " << y;
            ASSERT_EQ(p[2], x) << "gl_FragCoord.x of column " << x;
            const double texY = (fromBottom + 0.5) / image.height;
            ASSERT_NEAR(p[1], texY * 255.0, 1.0) << "TexCoords.y of PNG row " << y;
        }
}

TEST_F(UserEffects, TimeDrivesAWave) {
    // Frame 30 of a headless run is at 30/60 s.
    const double time = 0.5;
    const Image plain31 = render("plain31", {"--effects", "none", "--frames", "31"});
    const Image expected = mapPixels(plain31, [&](double* c, uint32_t x, uint32_t) {
        const double wave = 0.5 + 0.5 * std::sin((x + 0.5) * 0.15 + time * 6.0);
        for (int i = 0; i < 3; ++i) c[i] *= wave;
    });
    expectMatch(render("wave", {"--effect", effect("wave.frag"), "--frames", "31"}), expected,
                "wave");
    // At time 0 the wave is elsewhere.
    const Image wave0 = render("wave0", {"--effect", effect("wave.frag")});
    EXPECT_FALSE(compareImages(wave0, expected, kGoldenTolerance).passed);
}

TEST_F(UserEffects, EngineUniformsAreFilledByName) {
    const Image image = render("uniforms", {"--effect", effect("uniforms.frag"), "--frames", "31"});
    const uint8_t* p = pixel(image, 3, 3);
    EXPECT_EQ(p[0], 30);                // frame
    EXPECT_NEAR(p[1], 0.5 * 255, 1.0);  // time = 30 / 60 s
    EXPECT_EQ(p[2], 160);               // resolution.x
    EXPECT_EQ(p[3], 90);                // resolution.y
}

TEST_F(UserEffects, OtherGlObservablesBehaveAsInGl) {
    const Image image = render("conventions", {"--effect", effect("conventions.frag")});
    for (uint32_t y = 0; y < image.height; y += 5)
        for (uint32_t x = 0; x < image.width; x += 5) {
            const uint8_t* p = pixel(image, x, y);
            ASSERT_NEAR(p[0], 127.5, 1.0) << "gl_FragCoord.z of the full-screen pass";
            ASSERT_EQ(p[1], 255) << "dFdy and dFdx point up and right";
            ASSERT_EQ(p[2], 255) << "gl_FrontFacing";
        }
}

TEST_F(UserEffects, ChainMixesBuiltinNamesAndFilesInOrder) {
    auto invert = [](double* c, uint32_t, uint32_t) {
        for (int i = 0; i < 3; ++i) c[i] = 1.0 - c[i];
    };
    const Image expected = mapPixels(mapPixels(plain(), invert), sepia);
    expectMatch(render("invert_sepia", {"--effects", "invert", "--effect", effect("sepia.frag")}),
                expected, "invert_sepia");
    const Image reversed = mapPixels(mapPixels(plain(), sepia), invert);
    expectMatch(render("sepia_invert", {"--effect", effect("sepia.frag"), "--effects", "invert"}),
                reversed, "sepia_invert");
}

// Sky pixels are exactly 1.0 (red, blue 255); crystal pixels are nearer (green, blue < 255).
void expectDepthPicture(const Image& image) {
    size_t sky = 0, near = 0;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            const uint8_t* p = pixel(image, x, y);
            if (p[0] == 255 && p[1] == 0) {
                ++sky;
                ASSERT_EQ(p[2], 255);  // exactly 1.0
            } else {
                ASSERT_EQ(p[0], 0);
                ASSERT_EQ(p[1], 255);
                ++near;
                ASSERT_LT(p[2], 255);
            }
        }
    const double total = image.width * image.height;
    EXPECT_GT(near / total, 0.02) << "the crystals cover part of the picture";
    EXPECT_GT(sky / total, 0.5) << "the sky covers most of it";
}

TEST_F(UserEffects, DepthTextureIsTheSceneDepth) {
    const Image image = render("depth", {"--effect", effect("depth.frag")});
    expectDepthPicture(image);
    // Looking straight up, away from the crystals: sky only.
    const Image up = render(
        "depth_up", {"--effect", effect("depth.frag"), "--camera", "-1.5,1.3,-0.81:0,1,0.01"});
    for (size_t i = 0; i < up.rgba.size(); i += 4) ASSERT_EQ(up.rgba[i], 255) << "sky only";
}

// Under MSAA the scene pass resolves the depth (VK_KHR_depth_stencil_resolve, sample 0):
// lavapipe offers it.
TEST_F(UserEffects, DepthTextureUnderMsaaIsResolved) {
    const Image msaa = render("depth_msaa", {"--effect", effect("depth.frag"), "--msaa", "4"});
    expectDepthPicture(msaa);
    // The same picture as without MSAA but for the crystals' edges.
    const Image single = render("depth_single", {"--effect", effect("depth.frag")});
    expectMatch(msaa, single, "depth_msaa", Tolerance{24, 0.05, 10.0});
    // depthTexture last in a longer chain under MSAA: it still reads the scene depth.
    expectMatch(
        render("chain_depth_msaa", {"--msaa", "4", "--effect", effect("sepia.frag"), "--effect",
                                    effect("generator.frag"), "--effect", effect("depth.frag")}),
        msaa, "chain_depth_msaa", Tolerance{0, 0.0, 1000.0});
}

TEST_F(UserEffects, AGeneratorNeedsNoScreenTexture) {
    const Image image = render("generator", {"--effect", effect("generator.frag")});
    for (size_t i = 0; i < image.rgba.size(); i += 4) {
        ASSERT_NEAR(image.rgba[i], 64, 1);
        ASSERT_NEAR(image.rgba[i + 1], 128, 1);
        ASSERT_NEAR(image.rgba[i + 2], 191, 1);
    }
}

TEST_F(UserEffects, UnknownUniformsReadZeroAndAreListedOnce) {
    const RunResult run = runCrystals("unknown", {"--effect", effect("unknown.frag")});
    ASSERT_EQ(run.status, 0) << run.log;
    EXPECT_CONTAINS(run.log, "[warning] effect ");
    EXPECT_CONTAINS(run.log, "does not fill float gain, sampler2D noise, samplerCube environment");
    EXPECT_EQ(run.log.find("does not fill"), run.log.rfind("does not fill")) << "listed once";
    expectMatch(loadPng(workDir() / "unknown.png"), plain(), "unknown");
}

// Issue 34: a mat2 refused the whole effect. Every non-opaque type loads and reads zero, from a
// run-time compile and from resgen bake's archive.
TEST_F(UserEffects, UniformsOfEveryTypeReadZero) {
    const RunResult loaded = runCrystals("every_type", {"--effect", effect("every_type.frag")});
    ASSERT_EQ(loaded.status, 0) << loaded.log;
    expectMatch(loadPng(workDir() / "every_type.png"), plain(), "every_type");
    const fs::path archive = workDir() / "every_type.res";
    const int baked = run({RESGEN_BIN, "bake", "--name", "every_type", "--frag",
                           effect("every_type.frag"), "-o", archive.string()},
                          {.cwd = workDir(), .log = workDir() / "every_type_bake.log"});
    ASSERT_EQ(baked, 0) << readFile(workDir() / "every_type_bake.log");
    expectMatch(
        render("every_type_baked", {"--assets", archive.string(), "--effects", "every_type"}),
        plain(), "every_type_baked");
}

TEST_F(UserEffects, UnusedUniformsAreAllowed) {
    const RunResult run = runCrystals("unused", {"--effect", effect("unused_uniform.frag")});
    ASSERT_EQ(run.status, 0) << run.log;
    const Image expected = mapPixels(plain(), [](double* c, uint32_t, uint32_t) {
        for (int i = 0; i < 3; ++i) c[i] = 1.0 - c[i];
    });
    expectMatch(loadPng(workDir() / "unused.png"), expected, "unused_uniform");
}

TEST_F(UserEffectErrors, SyntaxErrorGivesTheLineAndFails) {
    expectEffectRefused("syntax_error", "syntax_error.frag",
                        {effect("syntax_error.frag") + ":6: ", "syntax error"});
}

TEST_F(UserEffectErrors, MissingFileIsNamed) {
    expectEffectRefused("missing", "no_such.frag",
                        {effect("no_such.frag") + ": cannot open: No such file or directory"});
}

TEST_F(UserEffectErrors, TwoOutputsAreRefused) {
    expectEffectRefused("two_outputs", "two_outputs.frag",
                        {"2 fragment outputs ('colour', 'extra'); exactly one is supported"});
}

TEST_F(UserEffectErrors, UpperLeftOriginIsRefusedAtLoadTime) {
    expectEffectRefused("upper_left", "upper_left.frag",
                        {effect("upper_left.frag") + ":2: layout(origin_upper_left)"});
}

TEST_F(UserEffectErrors, EngineUniformOfAnotherTypeIsRefused) {
    expectEffectRefused("wrong_type", "wrong_type.frag",
                        {"uniform time is declared as int; the engine fills it as a float"});
}

TEST_F(UserEffectErrors, UnknownEffectNameListsTheChoices) {
    const RunResult run = runCrystals("unknown_name", {"--effects", "blur,sepia"});
    EXPECT_NE(run.status, 0);
    EXPECT_CONTAINS(run.log,
                    "--effects: unknown effect \"sepia\"; the built-in effects are "
                    "copy, invert, blur");
}

// resgen bake, then --assets: the same image as the run-time compile, without compiling.
TEST_F(UserEffects, BakedEffectRendersAsTheRuntimeCompile) {
    const fs::path archive = workDir() / "sepia.res";
    const int baked = run({RESGEN_BIN, "bake", "--name", "sepia", "--frag", effect("sepia.frag"),
                           "-o", archive.string()},
                          {.cwd = workDir(), .log = workDir() / "bake.log"});
    ASSERT_EQ(baked, 0) << readFile(workDir() / "bake.log");
    const Image runtime = render("sepia_runtime", {"--effect", effect("sepia.frag")});
    const Image fromArchive =
        render("sepia_baked", {"--assets", archive.string(), "--effects", "sepia"});
    expectMatch(fromArchive, runtime, "sepia_baked", Tolerance{0, 0.0, 1000.0});
    // An unknown name now lists the archive's programs too.
    const RunResult run =
        runCrystals("unknown_in_archive", {"--assets", archive.string(), "--effects", "sepya"});
    EXPECT_NE(run.status, 0);
    EXPECT_CONTAINS(run.log, "holds sepia");
}

TEST_F(UserEffectErrors, BakeReportsCompileErrors) {
    const fs::path log = workDir() / "bake_error.log";
    const int status = run({RESGEN_BIN, "bake", "--name", "bad", "--frag",
                            effect("syntax_error.frag"), "-o", (workDir() / "bad.res").string()},
                           {.cwd = workDir(), .log = log});
    EXPECT_EQ(status, 1);
    EXPECT_CONTAINS(readFile(log), effect("syntax_error.frag") + ":6: ");
    EXPECT_FALSE(fs::exists(workDir() / "bad.res"));
}

// --shader-dir compiles the built-in programs at run time: the same picture as the embedded,
// build-time programs.
TEST_F(UserEffects, ShaderDirGivesTheEmbeddedPicture) {
    const Image embedded = render("blur_embedded", {"--effects", "blur"});
    const Image runtime =
        render("blur_shader_dir", {"--shader-dir", CRYSTALS_SHADERS, "--effects", "blur"});
    expectMatch(runtime, embedded, "blur_shader_dir", Tolerance{0, 0.0, 1000.0});
}

}  // namespace
