// The window on Wayland, as a user of a Wayland desktop runs it: Debian's Wayland GLFW, the
// same crystals binary, a headless Weston 10 (pixman renderer, desktop shell) of each test's
// own, lavapipe, every run under --validate. Input comes through --script (frame k at k/60 s),
// so the window's frames can be compared with headless renders of the same frame; the
// compositor's own screenshot shows that what it displays is that frame.
#include <chrono>
#include <thread>

#include "screen_search.hpp"
#include "wayland_fixture.hpp"

namespace fs = std::filesystem;
namespace t = crystals::test;

namespace {

constexpr const char* kSize = "480x270";

std::string sizeOf(const t::Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

class Wayland : public t::WaylandTest {};

// --present auto picks the swapchain (no X server to put images to); the compositor's
// screenshot holds the headless render of the same still frame, wherever the shell put the
// window (below its panel, inside GLFW's decorations).
TEST_F(Wayland, TheCompositorShowsTheHeadlessFrame) {
    startWeston();
    if (IsSkipped()) return;
    const fs::path dir = workDir("on_screen");
    // FIFO: the compositor paces the frames, so the 300 ticks last at least 5 s.
    const pid_t pid =
        t::spawn(program({"--size", kSize, "--script", "P@20,Escape@320"}), options(dir));
    const bool drawn = t::logShows(dir / "log.txt", "screenshot: wrote", 1);
    const fs::path screen = drawn ? weston().screenshot(dir) : fs::path();
    const auto status = t::waitFor(pid, 120.0);
    if (!status) t::kill(pid);
    const std::string log = t::readFile(dir / "log.txt");
    ASSERT_TRUE(drawn) << log;
    ASSERT_TRUE(status.has_value()) << "Escape did not end the program: " << log;
    EXPECT_EQ(*status, 0) << log;
    EXPECT_NE(log.find("presentation: swapchain"), std::string::npos) << log;
    EXPECT_EQ(log.find("[warning]"), std::string::npos) << log;
    ASSERT_FALSE(screen.empty()) << t::readFile(dir / "screenshooter.log");

    const t::Image reference = headless("on_screen_headless", {"--size", kSize});
    const t::Image shown = t::loadPng(screen);
    EXPECT_EQ(sizeOf(shown), "1280x720");
    const auto at = t::findFrame(shown, reference);
    if (!at) t::writeFailureImages(dir, "compositor", shown, reference);
    ASSERT_TRUE(at.has_value()) << "the frame is nowhere in the compositor's screenshot " << screen;
    EXPECT_GE(at->y, 32u) << "the frame overlaps the shell's 32-pixel panel";
    expectMatch(t::cropOpaque(shown, *at, reference.width, reference.height),
                t::cropOpaque(reference, {}, reference.width, reference.height), "compositor");
}

// F, G and H start their animations as headless --events do; Tab shows the overlay and hides
// it again (then the frame is the headless one again).
TEST_F(Wayland, AnimationKeysAndTabMatchHeadless) {
    startWeston();
    if (IsSkipped()) return;
    const auto r = run("keys", {"--size", kSize, "--script",
                                "F@1,P@16,G@40,P@70,H@100,P@115,Tab@116,P@117,Tab@118,P@119,"
                                "Escape@120"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 5u) << r.log;
    auto at = [&](uint32_t frame) {
        return headless(
            "keys_" + std::to_string(frame),
            {"--size", kSize, "--events", "F@1,G@40,H@100", "--frames", std::to_string(frame + 1)});
    };
    expectMatch(r.shots[0], at(16), "emerald_risen");
    expectMatch(r.shots[1], at(70), "polyhedron_half");
    expectMatch(r.shots[2], at(115), "torus_quarter");
    const t::Image hidden = at(119);
    EXPECT_FALSE(t::compareImages(r.shots[3], hidden, t::kGoldenTolerance).passed)
        << "the overlay did not show";
    expectMatch(r.shots[4], hidden, "overlay_hidden_again");
}

// The overlay from the start (--overlay), drawn over the frame, hidden by Tab.
TEST_F(Wayland, OverlayOptionShowsThePanel) {
    startWeston();
    if (IsSkipped()) return;
    const auto r = run(
        "overlay", {"--size", kSize, "--overlay", "-l", "0", "--script", "P@1,Tab@2,P@3,Escape@4"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 2u) << r.log;
    EXPECT_NE(r.log.find("overlay: scale 1.00 in 480x270"), std::string::npos) << r.log;
    const t::Image plain = headless("overlay_headless", {"--size", kSize});
    EXPECT_FALSE(t::compareImages(r.shots[0], plain, t::kGoldenTolerance).passed)
        << "the overlay did not show";
    expectMatch(r.shots[1], plain, "overlay_hidden");
}

// The surface leaves its size to the window (Wayland's currentExtent 0xFFFFFFFF): the
// swapchain follows each resize, full screen fills the output and F11 comes back.
TEST_F(Wayland, ResizeFullscreenAndBack) {
    startWeston();
    if (IsSkipped()) return;
    const auto r = run("resize", {"--size", kSize, "--script",
                                  "size=400x300@3,P@6,size=800x450@10,P@14,F11@18,P@26,F11@30,"
                                  "P@38,size=301x170@40,P@44,Escape@46"});
    expectClean(r);
    ASSERT_EQ(r.shots.size(), 5u) << r.log;
    EXPECT_EQ(sizeOf(r.shots[0]), "400x300");
    EXPECT_EQ(sizeOf(r.shots[1]), "800x450");
    EXPECT_EQ(sizeOf(r.shots[2]), "1280x720");
    EXPECT_EQ(sizeOf(r.shots[3]), "800x450");
    EXPECT_EQ(sizeOf(r.shots[4]), "301x170");
    for (const char* size : {"400x300", "800x450", "1280x720", "301x170"})
        EXPECT_NE(r.log.find(std::string("swapchain: ") + size), std::string::npos) << r.log;
    expectMatch(r.shots[1], headless("resize_800", {"--size", "800x450"}), "resized_800x450");
    expectMatch(r.shots[2], headless("resize_full", {"--size", "1280x720"}), "fullscreen");
    expectMatch(r.shots[4], headless("resize_301", {"--size", "301x170"}), "resized_301x170");
}

// X11 images need an X window: on Wayland, --present x11 is refused and says what to use.
TEST_F(Wayland, PresentX11IsRefused) {
    startWeston();
    if (IsSkipped()) return;
    const auto r = run("x11", {"--present", "x11", "--size", kSize, "--script", "Escape@1"});
    EXPECT_EQ(r.status, 1) << r.log;
    EXPECT_NE(r.log.find("--present x11: the window is not an X11 window (use --present "
                         "swapchain)"),
              std::string::npos)
        << r.log;
}

}  // namespace
