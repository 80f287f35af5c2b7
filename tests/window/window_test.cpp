// The real window on Xvfb and lavapipe, every run under --validate (any validation message
// makes the program exit 3), each test once per presentation: the Vulkan swapchain, and X11
// images (what --present auto picks for lavapipe on Xvfb, a server without DRI3). Input comes
// through --script, which feeds the handlers the GLFW callbacks call, frame k at k/60 s as
// headless, so window screenshots can be compared with headless renders of the same frame; one test
// drives the window through X itself (xdotool keys and resize, a WM_DELETE_WINDOW close,
// x11_grab's read of the window's pixels).
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <thread>

#include "support/image_compare.hpp"
#include "support/process.hpp"
#include "support/sanitizer_allowance.hpp"
#include "support/temp_dir.hpp"
#include "test_display.hpp"

namespace fs = std::filesystem;
namespace t = crystals::test;

namespace {

constexpr const char* kSize = "480x270";

struct WindowRun {
    int status = -1;
    std::string log;
    std::vector<t::Image> shots;  // in the order the program wrote them
    std::vector<fs::path> paths;
    fs::path dir;  // the run's working folder
};

std::vector<fs::path> screenshotsIn(const fs::path& dir, const std::string& log) {
    std::vector<fs::path> paths;
    static const std::regex line(R"(screenshot: wrote (\S+\.png))");
    for (auto it = std::sregex_iterator(log.begin(), log.end(), line); it != std::sregex_iterator();
         ++it)
        paths.push_back(dir / (*it)[1].str());
    return paths;
}

void expectClean(const WindowRun& r) {
    EXPECT_EQ(r.status, 0) << r.log;
    EXPECT_EQ(r.log.find("[warning]"), std::string::npos) << r.log;
    EXPECT_EQ(r.log.find("[error]"), std::string::npos) << r.log;
}

void expectDiffer(const t::Image& a, const t::Image& b, const std::string& what) {
    EXPECT_FALSE(t::compareImages(a, b, t::kGoldenTolerance).passed)
        << what << ": the images match";
}

// The share of pixels that differ by more than the golden threshold in a rectangle given in
// fractions of the image (x0, y0 from the top left).
double changedShare(const t::Image& a, const t::Image& b, double x0, double y0, double x1,
                    double y1) {
    if (a.width != b.width || a.height != b.height) return 1.0;
    size_t changed = 0, total = 0;
    for (uint32_t y = uint32_t(y0 * a.height); y < uint32_t(y1 * a.height); ++y)
        for (uint32_t x = uint32_t(x0 * a.width); x < uint32_t(x1 * a.width); ++x) {
            const size_t i = (size_t(y) * a.width + x) * 4;
            int d = 0;
            for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a.rgba[i + c] - b.rgba[i + c]));
            changed += d > t::kGoldenTolerance.perPixelThreshold;
            ++total;
        }
    return total ? double(changed) / double(total) : 0.0;
}

// x11_grab's output: "W H\n", then RGBA rows top-down.
t::Image readGrab(const fs::path& path) {
    const std::string bytes = t::readFile(path);
    t::Image image;
    std::istringstream header(bytes.substr(0, bytes.find('\n')));
    header >> image.width >> image.height;
    const size_t start = bytes.find('\n') + 1;
    if (start == 0 || bytes.size() - start != size_t(image.width) * image.height * 4) return {};
    image.rgba.assign(bytes.begin() + start, bytes.end());
    return image;
}

std::string sizeOf(const t::Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

// The id of the window process `pid` opened, as xdotool finds it within 60 s; empty if none.
std::string windowOf(pid_t pid) {
    const std::string id = t::output(
        {"xdotool", "search", "--sync", "--pid", std::to_string(pid), "--name", "^Demo Math"},
        60.0);
    return id.substr(0, id.find('\n'));
}

// Waits up to 20 s for `text` to appear `count` times in the log file `log`.
bool logShows(const fs::path& log, const std::string& text, size_t count) {
    for (int i = 0; i < 400; ++i) {
        const std::string now = t::readFile(log);
        size_t n = 0;
        for (size_t at = now.find(text); at != std::string::npos; at = now.find(text, at + 1)) ++n;
        if (n >= count) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
}

// Where to click the overlay control `name`, as xdotool's X and Y: the centre of its rectangle
// in the last "overlay: controls:" line of `log` (Overlay::controlsChange, at -l 0), once that
// line has `name` and `also` (if given). Waits up to 20 s; nullopt if it never does.
std::optional<std::array<std::string, 2>> controlCentre(const fs::path& log,
                                                        const std::string& name,
                                                        const std::string& also = {}) {
    const std::string head = "overlay: controls:";
    for (int i = 0; i < 400; ++i) {
        const std::string text = t::readFile(log);
        const size_t at = text.rfind(head);
        const size_t end = at == std::string::npos ? at : text.find('\n', at);
        if (end != std::string::npos) {  // a whole line
            const std::string line = text.substr(at, end - at);
            const size_t item = line.find(" " + name + " at ");
            float x = 0, y = 0, w = 0, h = 0;
            if (item != std::string::npos &&
                (also.empty() || line.find(" " + also + " at ") != std::string::npos) &&
                std::sscanf(line.c_str() + item + name.size() + 5, "%f,%f %fx%f", &x, &y, &w, &h) ==
                    4)
                return std::array{std::to_string(int(x + w / 2)), std::to_string(int(y + h / 2))};
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return std::nullopt;
}

// The program `argv` started in `dir` (its log in dir/log.txt), and the id of its window; the
// id is empty, the program killed and the test failed if no window appeared. (Copied out of
// it rather than bound: clang 14 cannot capture structured bindings in lambdas.)
struct OpenWindow {
    pid_t pid;
    std::string id;
};
OpenWindow openWindow(const std::vector<std::string>& argv, const fs::path& dir) {
    const pid_t pid = t::spawn(argv, {.cwd = dir, .log = dir / "log.txt"});
    const std::string id = windowOf(pid);
    if (id.empty()) {
        t::kill(pid);
        ADD_FAILURE() << "the window did not appear: " << t::readFile(dir / "log.txt");
    }
    return {pid, id};
}

// Runs xdotool with `args`, then leaves the program a few frames.
void xdotool(std::vector<std::string> args) {
    args.insert(args.begin(), "xdotool");
    EXPECT_EQ(t::run(args, {}), 0) << args[1];
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
}

struct TimedExit {
    std::optional<int> status;  // nullopt: still running after 10 s (then killed)
    double seconds;             // from the call to the exit
};
// Waits for `pid` to end after what the test just asked of it.
TimedExit exitAfter(pid_t pid) {
    const auto sent = std::chrono::steady_clock::now();
    const auto status = t::waitFor(pid, 10.0);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    if (!status) t::kill(pid);
    return {status, seconds};
}

// Escape through X: the program `pid` ends cleanly, status 0 and no warning or error in its
// log file `log`, whose text is returned.
std::string escapeAndExpectClean(const std::string& id, pid_t pid, const fs::path& log) {
    xdotool({"key", "--window", id, "Escape"});
    const auto [status, seconds] = exitAfter(pid);
    const std::string text = t::readFile(log);
    EXPECT_TRUE(status.has_value()) << "Escape did not end the program: " << text;
    EXPECT_EQ(status.value_or(-1), 0) << text;
    EXPECT_EQ(text.find("[warning]"), std::string::npos) << text;
    EXPECT_EQ(text.find("[error]"), std::string::npos) << text;
    return text;
}

// Every test runs in a temporary folder of its own (kept when it fails, with the failure
// images), one subfolder per program run.
class WindowTest : public testing::Test {
  protected:
    fs::path workDir(const std::string& name) const {
        const fs::path dir = dir_ / name;
        fs::create_directories(dir);
        return dir;
    }

    WindowRun runWindow(const std::string& name, std::vector<std::string> args) const {
        const fs::path dir = workDir(name);
        std::vector<std::string> argv = {CRYSTALS_BIN, "--validate", "--gpu", "llvmpipe"};
        argv.insert(argv.end(), args.begin(), args.end());
        WindowRun r;
        r.dir = dir;
        r.status = t::run(argv, {.cwd = dir, .log = dir / "log.txt"});
        r.log = t::readFile(dir / "log.txt");
        r.paths = screenshotsIn(dir, r.log);
        for (const auto& p : r.paths) r.shots.push_back(t::loadPng(p));
        return r;
    }

    t::Image headless(const std::string& name, std::vector<std::string> args) const {
        const fs::path dir = workDir(name);
        std::vector<std::string> argv = {CRYSTALS_BIN, "--headless", "--validate", "--gpu",
                                         "llvmpipe",   "--out",      "h.png"};
        argv.insert(argv.end(), args.begin(), args.end());
        const int status = t::run(argv, {.cwd = dir, .log = dir / "log.txt"});
        EXPECT_EQ(status, 0) << t::readFile(dir / "log.txt");
        return t::loadPng(dir / "h.png");
    }

    void expectMatch(const t::Image& actual, const t::Image& expected,
                     const std::string& what) const {
        const auto r = t::compareImages(actual, expected, t::kGoldenTolerance);
        if (!r.passed) t::writeFailureImages(dir_.path(), what, actual, expected);
        EXPECT_TRUE(r.passed) << what << ": " << r.summary;
    }

  private:
    t::TempDir dir_;
};

// The parameter: the --present value every window run of the test uses.
class Window : public WindowTest, public testing::WithParamInterface<std::string> {
  protected:
    std::string present() const { return GetParam(); }
    WindowRun run(const std::string& name, std::vector<std::string> args) const {
        args.insert(args.begin(), {"--present", present()});
        return runWindow(name + "_" + present(), args);
    }
    std::vector<std::string> program(std::vector<std::string> args) const {
        std::vector<std::string> argv = {CRYSTALS_BIN, "--validate", "--gpu",
                                         "llvmpipe",   "--present",  present()};
        argv.insert(argv.end(), args.begin(), args.end());
        return argv;
    }
    fs::path dir(const std::string& name) const { return workDir(name + "_" + present()); }
};

TEST_P(Window, FirstFrameMatchesHeadless) {
    const auto r = run("first_frame", {"--size", kSize, "--script", "P@0,Escape@1"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 1u) << r.log;
    EXPECT_EQ(sizeOf(r.shots[0]), kSize);
    EXPECT_TRUE(std::regex_search(r.paths[0].filename().string(),
                                  std::regex(R"(^crystals-\d{8}-\d{6}-\d{3}\.png$)")))
        << r.paths[0];
    expectMatch(r.shots[0], headless("first_frame_headless", {"--size", kSize}), "first_frame");
}

// F, G and H as headless --events: the same frames, and each crystal changed where it stands.
TEST_P(Window, AnimationKeysMatchHeadlessEvents) {
    const auto r = run("animations", {"--size", kSize, "--script",
                                      "P@0,F@1,P@16,G@40,P@70,H@100,P@115,Escape@116"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 4u) << r.log;
    const std::vector<std::string> events = {"--size", kSize, "--events", "F@1,G@40,H@100"};
    auto at = [&](uint32_t frame) {
        auto args = events;
        args.insert(args.end(), {"--frames", std::to_string(frame + 1)});
        return headless("animations_" + std::to_string(frame), args);
    };
    expectMatch(r.shots[1], at(16), "emerald_risen");
    expectMatch(r.shots[2], at(70), "polyhedron_half");
    expectMatch(r.shots[3], at(115), "torus_quarter");
    // Where each crystal is on the first frame (top-down fractions): emerald in the middle,
    // polyhedron upper left, torus knot lower right.
    EXPECT_GT(changedShare(r.shots[0], r.shots[1], 0.33, 0.25, 0.58, 0.72), 0.1) << "emerald";
    EXPECT_GT(changedShare(r.shots[0], r.shots[2], 0.26, 0.30, 0.46, 0.60), 0.1) << "polyhedron";
    EXPECT_GT(changedShare(r.shots[0], r.shots[3], 0.52, 0.70, 0.78, 1.00), 0.05) << "torus knot";
    // Each key moved only its own crystal: the torus knot's corner is as before F.
    EXPECT_LT(changedShare(r.shots[0], r.shots[1], 0.55, 0.80, 0.78, 1.00), 0.01);
}

// Keys 1, 2 toggle the --effects chain; the enabled ones still chain in order.
TEST_P(Window, EffectKeysToggleTheChain) {
    const auto r = run("effects", {"--size", kSize, "--effects", "invert,blur", "--script",
                                   "P@0,1@1,P@2,2@3,P@4,1@5,P@6,9@7,P@8,Escape@9"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 5u) << r.log;
    const auto both = headless("effects_both", {"--size", kSize, "--effects", "invert,blur"});
    const auto blur = headless("effects_blur", {"--size", kSize, "--effects", "blur"});
    const auto none = headless("effects_none", {"--size", kSize});
    const auto invert = headless("effects_invert", {"--size", kSize, "--effects", "invert"});
    expectMatch(r.shots[0], both, "invert_blur");
    expectMatch(r.shots[1], blur, "invert_off");
    expectMatch(r.shots[2], none, "both_off");
    expectMatch(r.shots[3], invert, "invert_on_again");
    expectMatch(r.shots[4], invert, "key_9_without_effect");
    expectDiffer(r.shots[2], r.shots[3], "inverted after the effect key");
}

// Resized, minimised and restored, full screen and back: each screenshot has the new size and
// the scene rendered at that size.
TEST_P(Window, ResizeMinimiseFullscreen) {
    std::istringstream geometry(t::output({"xdotool", "getdisplaygeometry"}));
    uint32_t screenW = 0, screenH = 0;
    geometry >> screenW >> screenH;
    ASSERT_GT(screenW, 0u) << "xdotool getdisplaygeometry failed";
    const auto r =
        run("resize", {"--size", kSize, "--script",
                       "size=400x300@3,P@6,iconify@8,restore@12,size=800x450@16,P@20,F11@24,P@30,"
                       "F11@34,P@40,size=333x222@42,size=301x170@43,P@46,Escape@48"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 5u) << r.log;
    EXPECT_EQ(sizeOf(r.shots[0]), "400x300");
    EXPECT_EQ(sizeOf(r.shots[1]), "800x450");
    EXPECT_EQ(r.shots[2].width, screenW);
    EXPECT_EQ(r.shots[2].height, screenH);
    EXPECT_EQ(sizeOf(r.shots[3]), "800x450");
    EXPECT_EQ(sizeOf(r.shots[4]), "301x170");
    expectMatch(r.shots[1], headless("resize_800", {"--size", "800x450"}), "resized_800x450");
    expectMatch(r.shots[4], headless("resize_301", {"--size", "301x170"}), "resized_301x170");
}

TEST_P(Window, FullscreenOptionFillsThePrimaryMonitor) {
    std::istringstream geometry(t::output({"xdotool", "getdisplaygeometry"}));
    uint32_t screenW = 0, screenH = 0;
    geometry >> screenW >> screenH;
    const auto r = run("fullscreen", {"-f", "--script", "P@1,F11@2,P@4,Escape@5"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 2u) << r.log;
    EXPECT_EQ(r.shots[0].width, screenW);
    EXPECT_EQ(r.shots[0].height, screenH);
    EXPECT_EQ(sizeOf(r.shots[1]), "1280x720");  // F11: the default window size
}

TEST_P(Window, MinimisedAtStartWaitsThenDraws) {
    const auto r =
        run("iconified", {"--size", kSize, "--script", "iconify@0,restore@5,P@10,Escape@11"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 1u) << r.log;
    EXPECT_EQ(sizeOf(r.shots[0]), kSize);
}

// The original's options keep their meaning in the window: -a (MSAA), -s, -l, and the long
// options of the headless program; --vsync off takes MAILBOX or IMMEDIATE on lavapipe.
TEST_P(Window, OptionsOfTheHeadlessProgramApply) {
    const std::vector<std::string> view = {"--size", kSize,      "--fov",
                                           "45",     "--camera", "2,0.5,2:-1,-0.2,-1"};
    auto args = view;
    args.insert(args.end(), {"-a", "4", "-s", "50", "-l", "0", "--vsync", "off", "--effects",
                             "invert", "--script", "P@0,Escape@1"});
    const auto r = run("options", args);
    expectClean(r);
    if (present() == "swapchain") {
        EXPECT_TRUE(r.log.find("MAILBOX") != std::string::npos ||
                    r.log.find("IMMEDIATE") != std::string::npos)
            << r.log;
    }
    ASSERT_EQ(r.shots.size(), 1u) << r.log;
    auto reference = view;
    reference.insert(reference.end(), {"--msaa", "4", "--effects", "invert"});
    expectMatch(r.shots[0], headless("options_headless", reference), "options");
}

// The headless program's --frames, --out and --events in the window: it closes by itself after
// --frames, writes the last frame to --out (or every frame to a pattern), and presses the
// --events keys by frame drawn.
TEST_P(Window, FramesOutAndEventsOfTheHeadlessProgram) {
    const auto r = run("frames_out", {"--size", kSize, "--events", "F@1", "--frames", "17", "--out",
                                      "last.png", "--script", "P@0"});
    expectClean(r);
    EXPECT_NE(r.log.find("window: 17 frames presented"), std::string::npos) << r.log;
    ASSERT_TRUE(fs::exists(r.dir / "last.png")) << r.log;
    expectMatch(
        t::loadPng(r.dir / "last.png"),
        headless("frames_out_headless", {"--size", kSize, "--events", "F@1", "--frames", "17"}),
        "frames_out_last");
    ASSERT_EQ(r.shots.size(), 1u) << r.log;
    expectDiffer(r.shots[0], t::loadPng(r.dir / "last.png"), "the emerald rose after F@1");

    const auto p = run("frames_pattern", {"--size", kSize, "--frames", "3", "--out", "f-%d.png"});
    expectClean(p);
    for (int k = 0; k < 3; ++k) {
        const fs::path frame = p.dir / ("f-" + std::to_string(k) + ".png");
        ASSERT_TRUE(fs::exists(frame)) << frame << "\n" << p.log;
        EXPECT_EQ(sizeOf(t::loadPng(frame)), kSize);
    }
    EXPECT_FALSE(fs::exists(p.dir / "f-3.png"));
}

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

TEST_P(Window, CloseStepAndDragExitCleanly) {
    const auto r = run("drag", {"--size", kSize, "--script", "P@0,drag=120:-40@2,P@3,close@4"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 2u) << r.log;
    // A quarter of the window's width turns the view by 11.25 degrees: the whole picture moves.
    EXPECT_GT(changedShare(r.shots[0], r.shots[1], 0, 0, 1, 1), 0.2);
}

TEST_P(Window, HeldArrowKeyMovesTheCamera) {
    const auto r = run("move", {"--size", kSize, "--script", "P@0,+Up@1,-Up@11,P@12,Escape@13"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 2u) << r.log;
    // 10 frames of 1/60 s at 6 units/s: one unit forward, as headless --camera puts it.
    const auto moved = headless(
        "moved", {"--size", kSize, "--camera", "-0.796474,0.797481,-0.307481:0.7,-0.5,0.5"});
    expectMatch(r.shots[1], moved, "moved_forward");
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

INSTANTIATE_TEST_SUITE_P(Present, Window, testing::Values("swapchain", "x11"),
                         [](const testing::TestParamInfo<std::string>& info) {
                             return info.param;
                         });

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

int main(int argc, char** argv) {
    testing::InitGoogleTest(&argc, argv);
    crystals::test::TestDisplay display;  // $DISPLAY, or a private Xvfb while the tests run
    return RUN_ALL_TESTS();
}
