// Options of the window program: --present and its automatic choice, and the usage errors
// (no display, --out without --frames, a bad --script).
#include "window_fixture.hpp"

namespace {

using namespace window_tests;

class WindowPresentation : public WindowTest {};
class WindowOptions : public WindowTest {};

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
    const fs::path dir = workDir("bad_present");
    const int status =
        t::run({CRYSTALS_BIN, "--present", "wsi"}, {.cwd = dir, .log = dir / "log.txt"});
    const std::string log = t::readFile(dir / "log.txt");
    EXPECT_EQ(status, 2) << log;
    EXPECT_NE(log.find("--present"), std::string::npos) << log;
    EXPECT_NE(log.find("auto, swapchain or x11"), std::string::npos) << log;
}

TEST_F(WindowOptions, NoDisplayExits4AndNamesHeadless) {
    const fs::path dir = workDir("no_display");
    const int status =
        t::run({CRYSTALS_BIN, "--size", kSize},
               {.cwd = dir,
                .log = dir / "log.txt",
                .env = {{"DISPLAY", std::nullopt}, {"WAYLAND_DISPLAY", std::nullopt}}});
    const std::string log = t::readFile(dir / "log.txt");
    EXPECT_EQ(status, 4) << log;
    EXPECT_NE(log.find("no display"), std::string::npos) << log;
    EXPECT_NE(log.find("--headless"), std::string::npos) << log;
    // A display that cannot be opened: glfwInit fails.
    const int unreachable =
        t::run({CRYSTALS_BIN}, {.cwd = dir,
                                .log = dir / "log2.txt",
                                .env = {{"DISPLAY", ":4999"}, {"WAYLAND_DISPLAY", std::nullopt}}});
    const std::string log2 = t::readFile(dir / "log2.txt");
    EXPECT_EQ(unreachable, 4) << log2;
    EXPECT_NE(log2.find("--headless"), std::string::npos) << log2;
}

TEST_F(WindowOptions, OutWithoutFramesIsAUsageError) {
    const fs::path dir = workDir("out_without_frames");
    const int status =
        t::run({CRYSTALS_BIN, "--out", "x.png"}, {.cwd = dir, .log = dir / "log.txt"});
    const std::string log = t::readFile(dir / "log.txt");
    EXPECT_EQ(status, 2) << log;
    EXPECT_NE(log.find("--out: in the window"), std::string::npos) << log;
    EXPECT_NE(log.find("--frames"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST_F(WindowOptions, BadScriptIsAUsageError) {
    const fs::path dir = workDir("bad_script");
    const int status =
        t::run({CRYSTALS_BIN, "--script", "F@x"}, {.cwd = dir, .log = dir / "log.txt"});
    const std::string log = t::readFile(dir / "log.txt");
    EXPECT_EQ(status, 2) << log;
    EXPECT_NE(log.find("--script"), std::string::npos) << log;
}

}  // namespace
