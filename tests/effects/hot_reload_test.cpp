// Hot reload under test: a long headless run writing every frame, its effect file rewritten
// while it runs. Later frames use the new shader; a broken rewrite logs the error (file:line)
// and keeps the last good pipeline.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <thread>

#include "effects_support.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

// Writes `text` to `path` as editors save: a temporary file renamed over it.
void saveAtomically(const fs::path& path, const std::string& text) {
    const fs::path temp = path.string() + ".tmp";
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        out << text;
    }
    fs::rename(temp, path);
}

std::string solid(const char* rgb) {
    return std::string(
               "#version 330 core\nout vec4 FragColor;\n\nvoid main() {\n    FragColor = "
               "vec4(") +
           rgb + ", 1.0);\n}\n";
}

// A run in the background, ended by SIGTERM (or killed, when that fails) at the latest when
// the object goes.
class Process {
  public:
    Process(const std::vector<std::string>& command, const SpawnOptions& options)
        : pid_(spawn(command, options)) {}
    ~Process() { stop(); }
    bool running() {
        if (pid_ > 0 && crystals::test::waitFor(pid_, 0.0)) pid_ = -1;
        return pid_ > 0;
    }
    // False when it did not end on SIGTERM within 10 s and was killed.
    bool stop() {
        if (pid_ <= 0) return true;
        const bool ended = crystals::test::stop(pid_, 10.0);
        pid_ = -1;
        return ended;
    }

  private:
    pid_t pid_ = -1;
};

// Polls `done` every 20 ms for up to `seconds`.
bool waitFor(const std::function<bool()>& done, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
        if (done()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return done();
}

fs::path framePath(const fs::path& dir, int k) {
    char name[32];
    std::snprintf(name, sizeof name, "f%06d.png", k);
    return dir / name;
}

// The highest frame written so far (frames are written in order, each atomically).
int lastFrame(const fs::path& dir) {
    int last = -1;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (n.size() == 11 && n[0] == 'f' && n.substr(7) == ".png")
            last = std::max(last, std::stoi(n.substr(1, 6)));
    }
    return last;
}

void expectSolid(const fs::path& png, uint8_t r, uint8_t g, uint8_t b) {
    const Image image = loadPng(png);
    ASSERT_FALSE(image.rgba.empty()) << png;
    for (size_t i = 0; i < image.rgba.size(); i += 4) {
        ASSERT_EQ(image.rgba[i], r) << png;
        ASSERT_EQ(image.rgba[i + 1], g) << png;
        ASSERT_EQ(image.rgba[i + 2], b) << png;
    }
}

// Waits until `count` more frames than now are written; returns the last one.
// Frames rendered before a reload took effect may still be in the encoders' queue (two per
// encoder thread) and in flight when it is logged, and are written after it, out of order: a
// frame this many past the last one written then is surely the new program's.
const int kFramesPastTheQueue = 2 * int(std::max(1u, std::thread::hardware_concurrency())) + 8;

int framesLater(const fs::path& dir, int count) {
    const int from = lastFrame(dir);
    int last = from;
    waitFor([&] { return (last = lastFrame(dir)) >= from + count; }, 60.0);
    return last;
}

// A long run writing every frame to DIR/f%06d.png, with `extra` options.
std::vector<std::string> reloadCommand(const fs::path& dir, const std::vector<std::string>& extra) {
    std::vector<std::string> command = {CRYSTALS_BIN,
                                        "--headless",
                                        "--validate",
                                        "--gpu",
                                        "llvmpipe",
                                        "--size",
                                        "32x18",
                                        "--frames",
                                        "1000000",
                                        "--log-level",
                                        "1",
                                        "--out",
                                        (dir / "f%06d.png").string()};
    command.insert(command.end(), extra.begin(), extra.end());
    return command;
}

class HotReload : public EffectsTest {
  protected:
    void runReload(const std::string& name, const fs::path& effectFile,
                   const std::vector<std::string>& extra, const std::function<void()>& change,
                   const std::function<void()>& breakIt, const std::function<void(int)>& checkOld,
                   const std::function<void(int)>& checkNew) const;
};

void HotReload::runReload(const std::string& name, const fs::path& effectFile,
                          const std::vector<std::string>& extra,
                          const std::function<void()>& change, const std::function<void()>& breakIt,
                          const std::function<void(int)>& checkOld,
                          const std::function<void(int)>& checkNew) const {
    const fs::path dir = workDir() / name;
    fs::create_directories(dir);
    const fs::path log = workDir() / (name + ".log");
    const std::vector<std::string> command = reloadCommand(dir, extra);
    Process p(command, {.cwd = workDir(), .log = log});
    // Frames are written in the order the encoders finish them: frame 0 may come after frame 3.
    ASSERT_TRUE(
        waitFor([&] { return fs::exists(framePath(dir, 0)) && lastFrame(dir) >= 3; }, 120.0))
        << readFile(log);
    checkOld(0);

    change();
    ASSERT_TRUE(waitFor([&] { return readFile(log).find("reloaded ") != std::string::npos; }, 30.0))
        << readFile(log);
    const int changed = framesLater(dir, kFramesPastTheQueue);
    checkNew(changed);
    EXPECT_NE(readFile(log).find(" ms (compile "), std::string::npos);

    breakIt();
    ASSERT_TRUE(
        waitFor([&] { return readFile(log).find("reload failed") != std::string::npos; }, 30.0))
        << readFile(log);
    const int after = framesLater(dir, kFramesPastTheQueue);
    checkNew(after);
    ASSERT_TRUE(p.running()) << "a broken rewrite must not stop the run: " << readFile(log);
    EXPECT_TRUE(p.stop()) << "it did not end on SIGTERM";
    const std::string text = readFile(log);
    EXPECT_NE(text.find(effectFile.string() + ":"), std::string::npos)
        << "the error names file:line: " << text;
}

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
