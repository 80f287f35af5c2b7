// --uniform [EFFECT:]NAME=VALUE sets an effect's own uniforms (they were always zero): a
// headless render of tint.frag (tint * gain as its colour) against the colour expected, the
// EFFECT: form picking one of two effects, and each misfit a usage error (exit 2) naming the
// setting and what was expected, with no image written. What nothing fills is reported once
// (not what --uniform sets, nor again at a reload); a reload that would drop a --uniform value
// (the uniform now of another type) is refused, the last good version running on.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "effects_support.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

class UniformOption : public EffectsTest {
  protected:
    // The colour of a pixel of the render, 0..255.
    std::array<int, 3> colour(const std::string& name, const std::vector<std::string>& args) {
        const Image image = render(name, args);
        if (image.rgba.empty()) return {-1, -1, -1};
        const uint8_t* p = pixel(image, 80, 45);
        return {p[0], p[1], p[2]};
    }
    void expectUsageError(const std::vector<std::string>& args, const std::string& message) {
        const RunResult r = runCrystals("refused", args);
        EXPECT_EQ(r.status, 2) << r.log;
        EXPECT_CONTAINS(r.log, "crystals: --uniform" + message);
        EXPECT_FALSE(fs::exists(workDir() / "refused.png"));
    }
};

void expectNear(const std::array<int, 3>& got, const std::array<double, 3>& expected) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c] * 255.0, 1.0) << "component " << c;
}

TEST_F(UniformOption, SetsTheEffectsOwnUniforms) {
    const std::string fx = effect("tint.frag");
    expectNear(colour("unset", {"--effect", fx}), {0, 0, 0});
    expectNear(
        colour("set", {"--effect", fx, "--uniform", "tint=0.2,0.4,1", "--uniform", "gain=0.5"}),
        {0.1, 0.2, 0.5});
}

// Two effects declare gain: without EFFECT both get it, with it only the one named.
TEST_F(UniformOption, EffectPicksOneOfTwo) {
    const fs::path second = workDir() / "second.frag";
    fs::copy_file(effect("tint.frag"), second);
    const std::vector<std::string> chain = {"--effect",      effect("tint.frag"), "--effect",
                                            second.string(), "--uniform",         "tint=1,1,1",
                                            "--uniform",     "gain=0.25"};
    expectNear(colour("both", chain), {0.25, 0.25, 0.25});
    std::vector<std::string> picked = chain;
    picked.insert(picked.end(), {"--uniform", effect("tint.frag") + ":gain=1"});
    expectNear(colour("first", picked), {0.25, 0.25, 0.25});  // the second draws last
    picked.insert(picked.end(), {"--uniform", second.string() + ":gain=0.75"});
    expectNear(colour("second", picked), {0.75, 0.75, 0.75});
}

TEST_F(UniformOption, MisfitsAreUsageErrors) {
    const std::string fx = effect("tint.frag");
    expectUsageError({"--effect", fx, "--uniform", "gian=1"},
                     " gian=1: no effect of the chain declares a uniform gian (one declared but "
                     "unused is compiled out); own uniforms: " +
                         fx + ": vec3 tint, float gain");
    expectUsageError({"--effect", fx, "--uniform", "tint=1"},
                     " tint=1: tint is a vec3 in " + fx + ": expected 3 numbers, got 1");
    expectUsageError({"--effect", fx, "--uniform", "blur:gain=1"},
                     " blur:gain=1: no effect of the chain is named blur (the chain: " + fx + ")");
    expectUsageError({"--effects", "blur", "--uniform", "gain=1"},
                     " gain=1: no effect of the chain declares a uniform gain (one declared but "
                     "unused is compiled out); own uniforms: blur: none");
    expectUsageError({"--effect", fx, "--uniform", "gain=nan"},
                     ": expected [EFFECT:]NAME=VALUE, VALUE 1 to 4 finite numbers");
    expectUsageError({"--effect", fx, "--uniform", "time=1"}, " time=1: time is set by the engine");
    expectUsageError({"--effects", "none", "--uniform", "gain=1"},
                     " gain=1: the chain has no effect to set it in (--effects none); --uniform "
                     "sets an effect's own uniforms");
}

// The warning lists what nothing fills: not a uniform --uniform sets; none when it sets all.
TEST_F(UniformOption, TheWarningListsOnlyWhatNothingFills) {
    const std::string fx = effect("tint.frag");
    RunResult r = runCrystals("one", {"--effect", fx, "--uniform", "tint=1,1,1"});
    ASSERT_EQ(r.status, 0) << r.log;
    EXPECT_CONTAINS(r.log, "[warning] effect " + fx + ": the engine does not fill float gain (");
    r = runCrystals("both", {"--effect", fx, "--uniform", "tint=1,1,1", "--uniform", "gain=1"});
    ASSERT_EQ(r.status, 0) << r.log;
    EXPECT_EQ(r.log.find("does not fill"), std::string::npos) << r.log;
}

// Waits up to 60 s for `part` in `log`.
bool logShows(const fs::path& log, const std::string& part) {
    for (int i = 0; i < 3000; ++i) {
        if (readFile(log).find(part) != std::string::npos) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
}

// Waits up to 60 s for frame `k` or a later one; the later frame's first pixel, red to blue.
std::array<int, 3> firstPixelFrom(const fs::path& dir, int k) {
    for (int i = 0; i < 3000 && lastFrame(dir) < k; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    char name[32];
    std::snprintf(name, sizeof name, "f%06d.png", lastFrame(dir));
    const Image image = loadPng(dir / name);
    if (image.rgba.empty()) return {-1, -1, -1};
    return {image.rgba[0], image.rgba[1], image.rgba[2]};
}

// A run in the background, ended by SIGTERM when the object goes.
struct Running {
    pid_t pid;
    ~Running() {
        if (pid > 0) stop(pid, 10.0);
    }
};

// A long headless run of tint.frag with both set: an edit to vec2 tint would drop tint's
// value (black frames): refused, naming the setting and both types; the frames stay red. An
// edit that adds a uniform reloads, and the warning names only the new one.
TEST_F(UniformOption, AReloadThatWouldDropAValueIsRefused) {
    const fs::path fx = workDir() / "fx.frag", log = workDir() / "reload.log";
    const fs::path frames = workDir() / "frames";
    fs::create_directories(frames);
    const std::string head = "#version 330 core\nout vec4 FragColor;\nuniform float gain;\n";
    saveAtomically(
        fx, head + "uniform vec3 tint;\nvoid main() { FragColor = vec4(tint * gain, 1.0); }\n");
    Running run{spawn({CRYSTALS_BIN, "--headless", "--validate", "--gpu", "llvmpipe", "--size",
                       "32x18", "--frames", "1000000", "--out", (frames / "f%06d.png").string(),
                       "--effect", fx.string(), "--uniform", "tint=1,0,0", "--uniform", "gain=1"},
                      {.cwd = workDir(), .log = log})};
    ASSERT_EQ(firstPixelFrom(frames, 0), (std::array<int, 3>{255, 0, 0})) << readFile(log);
    EXPECT_EQ(readFile(log).find("does not fill"), std::string::npos) << readFile(log);
    saveAtomically(
        fx, head + "uniform vec2 tint;\nvoid main() { FragColor = vec4(tint * gain, 0, 1); }\n");
    ASSERT_TRUE(logShows(log, "[error] effect " + fx.string() +
                                  ": --uniform tint=1,0,0 sets a vec3, and the reloaded program "
                                  "declares vec2 tint: a reload keeps every --uniform value"))
        << readFile(log);
    EXPECT_TRUE(logShows(log, "; the last good version keeps running")) << readFile(log);
    // Frames well past the encoders' queue at the refusal: still red.
    EXPECT_EQ(firstPixelFrom(frames, lastFrame(frames) + 40), (std::array<int, 3>{255, 0, 0}));
    saveAtomically(fx, head +
                           "uniform vec3 tint;\nuniform float extra;\n"
                           "void main() { FragColor = vec4(tint * gain + extra, 1.0); }\n");
    ASSERT_TRUE(logShows(log, "reloaded ")) << readFile(log);
    EXPECT_TRUE(logShows(log, "does not fill float extra (")) << readFile(log);
    EXPECT_TRUE(stop(run.pid, 10.0)) << "it did not end on SIGTERM";
    run.pid = -1;
    const std::string text = readFile(log);
    EXPECT_EQ(text.find("does not fill"), text.rfind("does not fill")) << text;
}

}  // namespace
