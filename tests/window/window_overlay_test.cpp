// The overlay in the window: its frame time, Tab, its controls (MSAA, vsync, the chain, the
// uniform sliders) clicked through X, and the mouse it takes over its panel.
#include "window_fixture.hpp"

namespace {

using namespace window_tests;

// The overlay's frame time is the interval between frames presented, as the title's and the
// closing line's frames/s count them (it once timed the gap after a draw: thousands of
// frames/s against a hundred). A wide factor: the two figures cover nearly the same frames.
TEST_P(Window, OverlayFrameTimeIsTheIntervalBetweenFrames) {
    const auto r =
        run("overlay_fps", {"--size", "640x360", "--overlay", "--frames", "90", "-l", "0"});
    expectClean(r);
    std::smatch closing, overlay;
    ASSERT_TRUE(std::regex_search(r.log, closing,
                                  std::regex(R"(window: 90 frames presented, ([0-9.]+) frames/s)")))
        << r.log;
    ASSERT_TRUE(
        std::regex_search(r.log, overlay, std::regex(R"(overlay: last shown ([0-9.]+) frames/s)")))
        << r.log;
    const double window = std::stod(closing[1]), shown = std::stod(overlay[1]);
    ASSERT_GT(window, 0.0) << r.log;
    EXPECT_LT(shown, 3.0 * window) << "the overlay's frames/s is not the frame rate: " << r.log;
    EXPECT_GT(shown, window / 3.0) << r.log;
}

// The overlay: shown by --overlay, hidden and shown again by Tab. Hidden, the frame is today's
// golden picture; shown, the same frame differs and is drawn again the same.
TEST_P(Window, OverlayTabHidesAndShowsIt) {
    const auto r = run("overlay_tab", {"--size", "320x180", "--overlay", "--script",
                                       "P@1,Tab@2,P@3,Tab@4,P@5,Escape@6"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 3u) << r.log;
    const t::Image golden = t::loadPng(fs::path(CRYSTALS_GOLDEN_DIR) / "first_frame.png");
    expectDiffer(r.shots[0], golden, "overlay shown");
    expectMatch(r.shots[1], golden, "overlay_hidden");
    expectMatch(r.shots[2], r.shots[0], "overlay_shown_again");
}

// The overlay's controls through X (xdotool), under --validate: an MSAA choice remakes the
// scene pass, the vsync box remakes the swapchain with the other present mode and back (with
// X11 images it is disabled and says why), an effect's down arrow reorders the chain, the
// add combo appends a built-in and an effect's remove button takes it out. Each click goes where
// the window logs that control to be (-l 0), so a change to the panel's layout moves them too.
TEST_P(Window, OverlayControlsSwitchMsaaVsyncAndEditTheChain) {
    const fs::path dir = this->dir("overlay_controls");
    const OpenWindow window = openWindow(
        program({"--size", "640x480", "--overlay", "--effects", "copy,invert", "-l", "0"}), dir);
    const pid_t pid = window.pid;
    const std::string id = window.id;
    if (id.empty()) return;
    auto click = [&](const std::string& x, const std::string& y) {
        xdotool({"mousemove", "--window", id, x, y});
        xdotool({"click", "1"});
    };
    // `also`: wait for a layout that has that control too (the chain's third row).
    auto clickOn = [&](const std::string& name, const std::string& also = {}) {
        const auto at = controlCentre(dir / "log.txt", name, also);
        if (!at) {
            ADD_FAILURE() << name
                          << " is not among the logged controls: " << t::readFile(dir / "log.txt");
            return;
        }
        click((*at)[0], (*at)[1]);
    };
    auto logged = [&](const std::string& text, size_t count = 1) {
        const bool shown = logShows(dir / "log.txt", text, count);
        EXPECT_TRUE(shown) << text << ": " << t::readFile(dir / "log.txt");
        return shown;
    };
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    xdotool({"key", "--window", id, "p"});
    logged("screenshot: wrote");
    clickOn("MSAA 4x");
    logged("MSAA: 4 sample(s) per pixel");
    xdotool({"key", "--window", id, "p"});
    logged("screenshot: wrote", 2);
    clickOn("vsync");
    if (present() == "swapchain") {
        logged("vsync off: present mode ");
        clickOn("vsync");
        logged("vsync on: present mode FIFO");
    } else {
        logged("vsync: off, X11 images do not wait for it (--present swapchain)");
    }
    clickOn("effect 1 down");
    logged("effect 1 (copy) moved down; chain: invert, copy");
    clickOn("add");
    clickOn("add blur");  // in the list the combo opened
    logged("blur appended; chain: invert, copy, blur");
    clickOn("MSAA 1x", "effect 3 box");
    logged("MSAA: 1 sample(s) per pixel");
    clickOn("effect 3 remove");
    logged("effect 3 (blur) removed; chain: invert, copy");

    const std::string log = escapeAndExpectClean(id, pid, dir / "log.txt");
    // The still scene below the frame panel, before and after 4x MSAA: its edges changed.
    const auto paths = screenshotsIn(dir, log);
    ASSERT_EQ(paths.size(), 2u) << log;
    EXPECT_GT(changedShare(t::loadPng(paths[0]), t::loadPng(paths[1]), 0.55, 0.55, 1, 1), 0.002);
}

// An effect's own uniform on the overlay (--uniform's slider): a click on the slider of gain,
// unset so its range is [0, 1], sets a value inside it, and the next frames draw it.
TEST_P(Window, UniformSliderChangesTheNextFrames) {
    const fs::path dir = this->dir("uniform_slider");
    fs::create_directories(dir);
    const fs::path fx = dir / "tint.frag";
    std::ofstream(fx)
        << "#version 330 core\nuniform vec3 tint;\nuniform float gain;\n"
           "out vec4 FragColor;\nvoid main() { FragColor = vec4(tint * gain, 1.0); }\n";
    const OpenWindow window =
        openWindow(program({"--size", "640x480", "--overlay", "--effect", fx.string(), "--uniform",
                            "tint=1,1,1", "-l", "0"}),
                   dir);
    const pid_t pid = window.pid;
    const std::string id = window.id;
    if (id.empty()) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    xdotool({"key", "--window", id, "p"});
    EXPECT_TRUE(logShows(dir / "log.txt", "screenshot: wrote", 1)) << t::readFile(dir / "log.txt");
    const auto at = controlCentre(dir / "log.txt", "effect 1 gain");
    ASSERT_TRUE(at) << t::readFile(dir / "log.txt");
    xdotool({"mousemove", "--window", id, (*at)[0], (*at)[1]});
    xdotool({"click", "1"});
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    xdotool({"key", "--window", id, "p"});
    EXPECT_TRUE(logShows(dir / "log.txt", "screenshot: wrote", 2)) << t::readFile(dir / "log.txt");
    // Clean but for the load's one warning that nothing fills gain (--uniform sets tint).
    xdotool({"key", "--window", id, "Escape"});
    const auto [status, seconds] = exitAfter(pid);
    const std::string log = t::readFile(dir / "log.txt");
    EXPECT_EQ(status.value_or(-1), 0) << log;
    EXPECT_EQ(log.find("[error]"), std::string::npos) << log;
    const size_t warning = log.find("[warning]");
    EXPECT_EQ(
        log.find("[warning] effect " + fx.string() + ": the engine does not fill float gain ("),
        warning)
        << log;
    EXPECT_EQ(log.find("[warning]", warning + 1), std::string::npos) << log;
    const auto paths = screenshotsIn(dir, log);
    ASSERT_EQ(paths.size(), 2u) << log;
    // Between the two panels, at the bottom: black (gain 0), then grey.
    const t::Image before = t::loadPng(paths[0]), after = t::loadPng(paths[1]);
    const size_t i = (size_t(before.height - 10) * before.width + before.width / 2) * 4;
    EXPECT_EQ(before.rgba[i], 0);
    // Where in [0, 1] depends on the layout (the control spans the label too): not 0 nor 1.
    EXPECT_GT(after.rgba[i], 25);
    EXPECT_LT(after.rgba[i], 230);
    EXPECT_EQ(after.rgba[i], after.rgba[i + 2]);
}

// The overlay through X itself (xdotool): Tab shows it, a drag over the panel leaves the
// camera alone while one beside it turns it, and a click on its F button starts the emerald.
TEST_F(WindowTest, OverlayTakesTheMouseOverItsPanel) {
    const fs::path dir = workDir("overlay_x11");
    const OpenWindow window =
        openWindow({CRYSTALS_BIN, "--validate", "--gpu", "llvmpipe", "--size", "640x360"}, dir);
    const pid_t pid = window.pid;
    const std::string id = window.id;
    if (id.empty()) return;
    auto waitForLog = [&](const std::string& text, size_t count) {
        return logShows(dir / "log.txt", text, count);
    };
    auto drag = [&](const char* x0, const char* y0, const char* x1, const char* y1) {
        xdotool({"mousemove", "--window", id, x0, y0});
        xdotool({"mousedown", "1"});
        xdotool({"mousemove", "--window", id, x1, y1});
        xdotool({"mouseup", "1"});
    };
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    xdotool({"key", "--window", id, "Tab"});
    EXPECT_TRUE(waitForLog("overlay shown", 1)) << t::readFile(dir / "log.txt");
    xdotool({"key", "--window", id, "p"});
    EXPECT_TRUE(waitForLog("screenshot: wrote", 1));
    drag("150", "250", "290", "200");  // on the panel (the left 320 pixels)
    xdotool({"key", "--window", id, "p"});
    EXPECT_TRUE(waitForLog("screenshot: wrote", 2));
    drag("420", "250", "560", "200");  // beside it
    xdotool({"key", "--window", id, "p"});
    EXPECT_TRUE(waitForLog("screenshot: wrote", 3));
    // The F button, first on the panel's first row (ImGui's default style: a 19-pixel title
    // bar, 8 pixels of padding, "F translate" 85 pixels wide).
    xdotool({"mousemove", "--window", id, "40", "36"});
    xdotool({"click", "1"});
    EXPECT_TRUE(waitForLog("emerald started from the overlay", 1)) << t::readFile(dir / "log.txt");
    const std::string log = escapeAndExpectClean(id, pid, dir / "log.txt");

    const auto paths = screenshotsIn(dir, log);
    ASSERT_EQ(paths.size(), 3u) << log;
    const t::Image before = t::loadPng(paths[0]), onPanel = t::loadPng(paths[1]),
                   beside = t::loadPng(paths[2]);
    // The scene below the frame panel (right, lower half): still after the drag on the panel,
    // moved after the one beside it.
    EXPECT_LT(changedShare(before, onPanel, 0.55, 0.55, 1, 1), 0.001);
    EXPECT_GT(changedShare(onPanel, beside, 0.55, 0.55, 1, 1), 0.2);
}

}  // namespace
