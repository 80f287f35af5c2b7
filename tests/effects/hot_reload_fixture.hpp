// What the hot-reload tests (hot_reload_test, slow_compile_reload_test) share: a long headless
// run in the background writing every frame, its effect file saved over as editors save, the
// frames it writes before and after a reload.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include "effects_support.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
namespace hot_reload_tests {

using namespace crystals::test;

inline std::string solid(const char* rgb) {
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
inline bool waitFor(const std::function<bool()>& done, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
        if (done()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return done();
}

inline fs::path framePath(const fs::path& dir, int k) {
    char name[32];
    std::snprintf(name, sizeof name, "f%06d.png", k);
    return dir / name;
}

inline void expectSolid(const fs::path& png, uint8_t r, uint8_t g, uint8_t b) {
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
inline const int kFramesPastTheQueue =
    2 * int(std::max(1u, std::thread::hardware_concurrency())) + 8;

inline int framesLater(const fs::path& dir, int count) {
    const int from = lastFrame(dir);
    int last = from;
    waitFor([&] { return (last = lastFrame(dir)) >= from + count; }, 60.0);
    return last;
}

// A long run writing every frame to DIR/f%06d.png, with `extra` options.
inline std::vector<std::string> reloadCommand(const fs::path& dir,
                                              const std::vector<std::string>& extra) {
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

inline void HotReload::runReload(const std::string& name, const fs::path& effectFile,
                                 const std::vector<std::string>& extra,
                                 const std::function<void()>& change,
                                 const std::function<void()>& breakIt,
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

}  // namespace hot_reload_tests
