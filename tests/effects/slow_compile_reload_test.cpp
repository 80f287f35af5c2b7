// Hot reload of an effect that is slow to compile: the frames keep coming while it compiles.
#include "hot_reload_fixture.hpp"

namespace {

using namespace hot_reload_tests;

// A fragment shader as slow to compile as an effect may be: 1,800 functions, none called (the
// SPIR-V, and so the pipeline, stay small), within the bound on what macros expand to (65,536
// tokens; the source itself is far below the size limit on effect sources), showing the screen
// as it is.
std::string slowToCompile() {
    std::string text =
        "#version 330 core\nin vec2 TexCoords;\nuniform sampler2D screenTexture;\nout vec4 "
        "FragColor;\n#define F1(n) vec3 f##n(vec3 v) { return v * 0.999 + sin(v.yzx) * 0.001; }\n";
    for (int level = 2; level <= 4; ++level) {
        text += "#define F" + std::to_string(level) + "(n)";
        for (int d = 0; d < 10; ++d)
            text += " F" + std::to_string(level - 1) + "(n##" + std::to_string(d) + ")";
        text += "\n";
    }
    text += "F4(a)";
    for (int b = 0; b < 8; ++b) text += " F3(b" + std::to_string(b) + ")";
    return text +
           "\nvoid main() {\n    FragColor = "
           "vec4(texture(screenTexture, TexCoords).rgb, 1.0);\n}\n";
}

// The compile runs off the frame loop: frames keep coming, drawn by the old program, until
// the new one is ready. Frames are counted as the test sees them written (sampled every 20 ms)
// within the compile's span, from the time the reload reports; nothing is asserted about speed.
TEST_F(HotReload, FramesKeepComingDuringASlowCompile) {
    const fs::path dir = workDir() / "slow";
    fs::create_directories(dir);
    const fs::path file = workDir() / "slow.frag";
    const fs::path log = workDir() / "slow.log";
    saveAtomically(file, solid("1.0, 0.0, 0.0"));
    Process p(reloadCommand(dir, {"--effect", file.string()}), {.cwd = workDir(), .log = log});
    ASSERT_TRUE(waitFor([&] { return lastFrame(dir) >= 3; }, 120.0)) << readFile(log);
    // The frame rate just before the save, as this machine gives it now (a loaded machine may
    // give a few frames a second).
    const int rateFrom = lastFrame(dir);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    const double framesPerMs = (lastFrame(dir) - rateFrom) / 500.0;

    const std::string slow = slowToCompile();
    const int before = lastFrame(dir);
    const auto saved = std::chrono::steady_clock::now();
    saveAtomically(file, slow);
    std::vector<std::pair<double, int>> seen;  // (ms since the save, last frame written)
    std::string text;
    ASSERT_TRUE(waitFor(
        [&] {
            const double ms =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - saved)
                    .count();
            seen.emplace_back(ms, lastFrame(dir));
            text = readFile(log);
            return text.find("reloaded ") != std::string::npos;
        },
        120.0))
        << text;
    const size_t at = text.find(" ms (compile ");
    ASSERT_NE(at, std::string::npos) << text;
    const double compileMs = std::stod(text.substr(at + 13));
    // It is the slowest compile the limits on effects allow (32 KiB, 65,536 tokens): on a
    // machine fast enough to finish it within 100 ms, frames in between cannot be told apart
    // from frames before or after, so nothing is shown either way.
    if (compileMs <= 100.0)
        GTEST_SKIP() << "the slowest shader the limits allow compiled in " << compileMs
                     << " ms: too quickly to see frames come meanwhile";
    // The compile ended just before the reload was logged (the last sample), and began
    // compileMs before that: the frames written in between, 40 ms (two samples) spared at
    // each end.
    const double end = seen.back().first, begin = end - compileMs;
    int first = before, during = before;
    for (const auto& [ms, k] : seen) {
        if (ms <= begin + 40.0) first = std::max(first, k);
        if (ms <= end - 40.0) during = std::max(during, k);
    }
    std::printf("compile %.0f ms: frames %d to %d written meanwhile\n", compileMs, first, during);
    // At the rate measured before, fewer than 6 frames fit the span: too few to tell frames
    // that stopped from frames that came slowly; said, not passed.
    if (framesPerMs * (end - begin - 80.0) < 6.0)
        GTEST_SKIP() << "at " << framesPerMs * 1000.0 << " frames/s before the save, the "
                     << compileMs << " ms compile spans too few frames to judge";
    EXPECT_GE(during - first, 3) << "frames stopped while the shader compiled: " << text;
    // The old program drew them.
    expectSolid(framePath(dir, during), 255, 0, 0);
    // Then the new one: the scene, not solid red. Frames rendered before the reload took
    // effect may still be in the encoders' queue, written after it was logged, so the check
    // looks at the frames that follow, up to 30 of them, for one the new program drew.
    auto solidRed = [&](int k) {
        // Two encoder threads write frames out of order: frame k may land after k + 1, which
        // lastFrame already counts. A frame file appears whole (renamed into place).
        if (!waitFor([&] { return fs::exists(framePath(dir, k)); }, 30.0)) return true;
        const Image image = loadPng(framePath(dir, k));
        if (image.rgba.empty()) return true;
        for (size_t i = 0; i < image.rgba.size(); i += 4)
            if (image.rgba[i] != 255 || image.rgba[i + 1] != 0 || image.rgba[i + 2] != 0)
                return false;
        return true;
    };
    const int reloadedAt = framesLater(dir, 1);
    bool drawn = false;
    for (int k = reloadedAt; k < reloadedAt + 30 && !drawn; ++k) {
        if (lastFrame(dir) < k) framesLater(dir, k - lastFrame(dir));
        drawn = lastFrame(dir) >= k && !solidRed(k);
    }
    EXPECT_TRUE(drawn) << "the reloaded program does not draw (30 frames after the reload)";
    EXPECT_TRUE(p.stop()) << "it did not end on SIGTERM";
}

}  // namespace
