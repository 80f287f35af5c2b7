// The window driven through X itself: xdotool's keys and resize, a WM_DELETE_WINDOW close,
// x11_grab's read of the window's pixels; each test once per presentation (window_test.cpp).
#include "window_fixture.hpp"

namespace {

using namespace window_tests;

TEST_P(Window, CloseStepAndDragExitCleanly) {
    const auto r = run("drag", {"--size", kSize, "--script", "P@0,drag=120:-40@2,P@3,close@4"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 2u) << r.log;
    // A quarter of the window's width turns the view by 11.25 degrees: the whole picture moves.
    EXPECT_GT(changedShare(r.shots[0], r.shots[1], 0, 0, 1, 1), 0.2);
}

// Through X itself: xdotool resizes the window and sends P and Escape to it, x11_grab reads
// what the window shows, and Escape exits within a second.
TEST_P(Window, RealX11KeysResizeAndEscape) {
    const fs::path dir = this->dir("x11");
    const OpenWindow window = openWindow(program({"--size", kSize, "--effects", "blur"}), dir);
    const pid_t pid = window.pid;
    const std::string id = window.id;
    if (id.empty()) return;
    auto xdotool = [&](std::vector<std::string> args) {
        args.insert(args.begin(), "xdotool");
        EXPECT_EQ(t::run(args, {}), 0) << args[1];
    };
    auto waitForLog = [&](const std::string& text, size_t count) {
        return logShows(dir / "log.txt", text, count);
    };
    // The title shows frames/s and the effects (refreshed twice a second, once frames run).
    const std::regex titled(R"(^Demo Math - [0-9.]+ frames/s - effects: blur)");
    std::string title;
    for (int i = 0; i < 100 && !std::regex_search(title, titled); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        title = t::output({"xdotool", "getwindowname", id});
    }
    EXPECT_TRUE(std::regex_search(title, titled)) << title;
    xdotool({"windowsize", id, "520", "300"});
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    // Hidden and shown again (what a window manager does on minimise, here without one).
    xdotool({"windowunmap", id});
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    xdotool({"windowmap", id});
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    xdotool({"key", "--window", id, "p"});
    EXPECT_TRUE(waitForLog("screenshot: wrote", 1)) << t::readFile(dir / "log.txt");
    EXPECT_EQ(t::run({X11_GRAB_BIN, id, (dir / "grab.rgba").string()}, {}), 0);
    xdotool({"key", "--window", id, "Escape"});
    const auto [status, seconds] = exitAfter(pid);
    const std::string log = t::readFile(dir / "log.txt");
    ASSERT_TRUE(status.has_value()) << "Escape did not end the program: " << log;
    EXPECT_EQ(*status, 0) << log;
    EXPECT_LT(seconds, 1.0 * t::kSanitizerAllowance) << log;
    EXPECT_EQ(log.find("[warning]"), std::string::npos) << log;
    EXPECT_EQ(log.find("[error]"), std::string::npos) << log;

    const auto paths = screenshotsIn(dir, log);
    ASSERT_EQ(paths.size(), 1u) << log;
    const auto shot = t::loadPng(paths[0]);
    EXPECT_EQ(sizeOf(shot), "520x300");
    // The window shows the very pixels of the headless render of the same (still) frame.
    const auto reference = headless("x11_headless", {"--size", "520x300", "--effects", "blur"});
    expectMatch(shot, reference, "x11_screenshot");
    // What the window shows, from the X server: the same pixels (X keeps no alpha).
    const t::Image grab = readGrab(dir / "grab.rgba");
    auto opaque = reference;
    for (size_t i = 3; i < opaque.rgba.size(); i += 4) opaque.rgba[i] = 255;
    expectMatch(grab, opaque, "x11_grab");
}

// Closing ends the program promptly: in well under a second on a quiet machine. The bound is
// loose because the suite runs on loaded machines; what it catches is a close that waits for
// something (a frame that never comes, a device that never idles), not speed.
TEST_P(Window, CloseButtonEndsTheProgramPromptly) {
    const fs::path dir = this->dir("close");
    const OpenWindow window = openWindow(program({"--size", kSize}), dir);
    const pid_t pid = window.pid;
    const std::string id = window.id;
    if (id.empty()) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ASSERT_EQ(t::run({X11_CLOSE_BIN, id}, {}), 0);
    const auto [status, seconds] = exitAfter(pid);
    const std::string log = t::readFile(dir / "log.txt");
    ASSERT_TRUE(status.has_value()) << "closing did not end the program: " << log;
    EXPECT_EQ(*status, 0) << log;
    EXPECT_LT(seconds, 5.0 * t::kSanitizerAllowance) << log;
}

}  // namespace
