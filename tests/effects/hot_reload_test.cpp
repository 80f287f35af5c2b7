// Hot reload under test: a long headless run writing every frame, its effect file rewritten
// while it runs. Later frames use the new shader; a broken rewrite logs the error (file:line)
// and keeps the last good pipeline.
#include "hot_reload_fixture.hpp"
#include "support/text_search.hpp"

namespace {

using namespace hot_reload_tests;
using crystals::test::occurrences;

TEST_F(HotReload, EffectFileRewrittenWhileRunning) {
    const fs::path file = workDir() / "reload.frag";
    saveAtomically(file, solid("1.0, 0.0, 0.0"));
    runReload(
        "reload", file, {"--effect", file.string()},
        [&] { saveAtomically(file, solid("0.0, 1.0, 0.0")); },
        [&] {
            saveAtomically(file,
                           "#version 330 core\nout vec4 FragColor;\nvoid main() {\n  "
                           "FragColor = vec4(0.0, 0.0, 1.0, 1.0)\n}\n");
        },
        [&](int) { expectSolid(framePath(workDir() / "reload", 0), 255, 0, 0); },
        [&](int k) { expectSolid(framePath(workDir() / "reload", k), 0, 255, 0); });
}

// A --uniform value survives the reload of a program that still declares the uniform.
TEST_F(HotReload, UniformValueSurvivesAReload) {
    const fs::path file = workDir() / "gain.frag";
    auto gainAs = [](const char* rgb) {
        return std::string(
                   "#version 330 core\nuniform float gain;\nout vec4 FragColor;\n"
                   "void main() {\n    FragColor = vec4(") +
               rgb + ", 1.0);\n}\n";
    };
    saveAtomically(file, gainAs("gain, 0.0, 0.0"));
    runReload(
        "gain", file, {"--effect", file.string(), "--uniform", "gain=0.4"},
        [&] { saveAtomically(file, gainAs("0.0, gain, 0.0")); },
        [&] { saveAtomically(file, gainAs("0.0, gain 0.0")); },
        [&](int) { expectSolid(framePath(workDir() / "gain", 0), 102, 0, 0); },
        [&](int k) { expectSolid(framePath(workDir() / "gain", k), 0, 102, 0); });
}

// A rewrite into a macro bomb is refused as a compile error is: logged, the run goes on.
TEST_F(HotReload, EffectRewrittenIntoAMacroBombIsRefused) {
    const fs::path file = workDir() / "bomb.frag";
    saveAtomically(file, solid("1.0, 0.0, 0.0"));
    std::string bomb = "#version 330 core\nout vec4 FragColor;\n#define A0 1.0\n";
    for (int i = 1; i <= 26; ++i)
        bomb += "#define A" + std::to_string(i) + " (A" + std::to_string(i - 1) + " + A" +
                std::to_string(i - 1) + ")\n";
    bomb += "void main() {\n  FragColor = vec4(A26);\n}\n";
    runReload(
        "bomb", file, {"--effect", file.string()},
        [&] { saveAtomically(file, solid("0.0, 1.0, 0.0")); }, [&] { saveAtomically(file, bomb); },
        [&](int) { expectSolid(framePath(workDir() / "bomb", 0), 255, 0, 0); },
        [&](int k) { expectSolid(framePath(workDir() / "bomb", k), 0, 255, 0); });
    EXPECT_NE(readFile(workDir() / "bomb.log")
                  .find(file.string() + ": its macros may expand it beyond the limit of 65536"),
              std::string::npos)
        << readFile(workDir() / "bomb.log");
}

// --shader-dir: a built-in effect's source edited while it runs.
TEST_F(HotReload, ShaderDirBuiltinRewrittenWhileRunning) {
    const fs::path dir = workDir() / "shader-dir";
    fs::copy(CRYSTALS_SHADERS, dir, fs::copy_options::recursive);
    const fs::path invert = dir / "post" / "invert.frag";
    runReload(
        "reload_builtin", invert, {"--shader-dir", dir.string(), "--effects", "invert"},
        [&] { saveAtomically(invert, solid("1.0, 1.0, 0.0")); },
        [&] {
            saveAtomically(invert,
                           "#version 330 core\nout vec4 FragColor;\nvoid main() {\n  "
                           "FragColor = undefined;\n}\n");
        },
        [&](int) {
            // Inverted scene: not the solid yellow yet.
            const Image first = loadPng(framePath(workDir() / "reload_builtin", 0));
            ASSERT_FALSE(first.rgba.empty());
            EXPECT_NE(first.rgba[2], 0);
        },
        [&](int k) { expectSolid(framePath(workDir() / "reload_builtin", k), 255, 255, 0); });
}

// --shader-dir: skybox.frag edited while it runs. On lavapipe the host draws the built-in sky;
// a skybox.frag of other code is drawn by the device, and the host takes the sky back when the
// file is the built-in program again (render/passes/host_sky_frames), under validation. With an
// effect, so that the scene colour is not the image read back: the device's frames leave it in
// the layout the effect sampled it in, which the host's must change before it draws again.
TEST_F(HotReload, ShaderDirSkyboxRewrittenAndRestored) {
    const fs::path dir = workDir() / "shader-dir";
    fs::copy(CRYSTALS_SHADERS, dir, fs::copy_options::recursive);
    const fs::path sky = dir / "scene" / "skybox.frag";
    const std::string original = readFile(sky);
    const fs::path frames = workDir() / "reload_sky";
    fs::create_directories(frames);
    const fs::path log = workDir() / "reload_sky.log";
    Process p(reloadCommand(frames, {"--shader-dir", dir.string(), "--effects", "invert",
                                     "--log-level", "0"}),
              {.cwd = workDir(), .log = log});
    auto corner = [&](int k) {  // the top left pixel: sky, in every frame of this still camera
        const Image image = loadPng(framePath(frames, k));
        EXPECT_FALSE(image.rgba.empty()) << framePath(frames, k);
        return image.rgba.empty()
                   ? std::vector<uint8_t>{}
                   : std::vector<uint8_t>(image.rgba.begin(), image.rgba.begin() + 3);
    };
    auto reloads = [&] { return occurrences(readFile(log), "reloaded skybox"); };
    ASSERT_TRUE(
        waitFor([&] { return fs::exists(framePath(frames, 0)) && lastFrame(frames) >= 3; }, 120.0))
        << readFile(log);
    const std::vector<uint8_t> hostSky = corner(0);
    const std::vector<uint8_t> yellowInverted = {0, 0, 255};
    ASSERT_NE(hostSky, yellowInverted);

    saveAtomically(sky,
                   "#version 330 core\nin vec3 direction;\nuniform samplerCube skybox;\n"
                   "uniform float skyLod;\nout vec4 FragColor;\nvoid main() {\n    FragColor = "
                   "vec4(1.0, 1.0, 0.0, 1.0) + 0.0 * textureLod(skybox, direction, skyLod);\n}\n");
    ASSERT_TRUE(waitFor([&] { return reloads() == 1; }, 30.0)) << readFile(log);
    EXPECT_EQ(corner(framesLater(frames, kFramesPastTheQueue)), yellowInverted);

    saveAtomically(sky, original);
    ASSERT_TRUE(waitFor([&] { return reloads() == 2; }, 30.0)) << readFile(log);
    EXPECT_EQ(corner(framesLater(frames, kFramesPastTheQueue)), hostSky);

    ASSERT_TRUE(p.running()) << readFile(log);
    EXPECT_TRUE(p.stop()) << "it did not end on SIGTERM";
    const std::string text = readFile(log);
    EXPECT_EQ(occurrences(text, "sky: drawn by the host"), 2u) << text;
    EXPECT_EQ(occurrences(text, "sky: drawn by the device"), 1u) << text;
    // Validation, on: its reports come as warnings from vulkan, then an error at the end.
    EXPECT_EQ(text.find("[warning] vulkan"), std::string::npos) << text;
    EXPECT_EQ(text.find("[error]"), std::string::npos) << text;
}

}  // namespace
