// Options of the window program: --present and its automatic choice, and the usage errors
// (no display, --out without --frames, a bad --script).
#include "window_fixture.hpp"

namespace {

using namespace window_tests;

// crystals itself (no --validate, no --gpu) in a folder of the test's: how it exits, what it logs.
class CommandLineTest : public WindowTest {
  protected:
    struct Exit {
        int status;
        std::string log;
    };
    Exit runCrystals(const std::string& name, std::vector<std::string> args,
                     const std::string& log = "log.txt",
                     std::map<std::string, std::optional<std::string>> env = {}) const {
        const fs::path dir = workDir(name);
        args.insert(args.begin(), CRYSTALS_BIN);
        const int status = t::run(args, {.cwd = dir, .log = dir / log, .env = std::move(env)});
        return {status, t::readFile(dir / log)};
    }
};
class WindowPresentation : public CommandLineTest {};
class WindowOptions : public CommandLineTest {};

// Without --present, lavapipe on Xvfb (no DRI3) presents X11 images, and says so.
TEST_F(WindowPresentation, AutoTakesX11ImagesForACpuDeviceWithoutDri3) {
    const auto r = runWindow("auto", {"--size", kSize, "--script", "P@0,Escape@1"});
    expectClean(r);
    EXPECT_NE(r.log.find("presentation: X11 images (a CPU device on an X server without DRI3"),
              std::string::npos)
        << r.log;
    ASSERT_EQ(r.shots.size(), 1u) << r.log;
    expectMatch(r.shots[0], headless("auto_headless", {"--size", kSize}), "auto");
}

TEST_F(WindowPresentation, BadPresentIsAUsageError) {
    const auto [status, log] = runCrystals("bad_present", {"--present", "wsi"});
    EXPECT_EQ(status, 2) << log;
    EXPECT_NE(log.find("--present"), std::string::npos) << log;
    EXPECT_NE(log.find("auto, swapchain or x11"), std::string::npos) << log;
}

TEST_F(WindowOptions, NoDisplayExits4AndNamesHeadless) {
    const auto [status, log] =
        runCrystals("no_display", {"--size", kSize}, "log.txt",
                    {{"DISPLAY", std::nullopt}, {"WAYLAND_DISPLAY", std::nullopt}});
    EXPECT_EQ(status, 4) << log;
    EXPECT_NE(log.find("no display"), std::string::npos) << log;
    EXPECT_NE(log.find("--headless"), std::string::npos) << log;
    // A display that cannot be opened: glfwInit fails.
    const auto [unreachable, log2] = runCrystals(
        "no_display", {}, "log2.txt", {{"DISPLAY", ":4999"}, {"WAYLAND_DISPLAY", std::nullopt}});
    EXPECT_EQ(unreachable, 4) << log2;
    EXPECT_NE(log2.find("--headless"), std::string::npos) << log2;
}

TEST_F(WindowOptions, OutWithoutFramesIsAUsageError) {
    const auto [status, log] = runCrystals("out_without_frames", {"--out", "x.png"});
    EXPECT_EQ(status, 2) << log;
    EXPECT_NE(log.find("--out: in the window"), std::string::npos) << log;
    EXPECT_NE(log.find("--frames"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(workDir("out_without_frames") / "x.png"));
}

TEST_F(WindowOptions, BadScriptIsAUsageError) {
    const auto [status, log] = runCrystals("bad_script", {"--script", "F@x"});
    EXPECT_EQ(status, 2) << log;
    EXPECT_NE(log.find("--script"), std::string::npos) << log;
}

}  // namespace
