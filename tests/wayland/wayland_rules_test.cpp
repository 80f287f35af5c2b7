// Wayland's own rules, on a headless Weston 10 of each test's own, under --validate: a surface
// the compositor does not show gets no frame callbacks, and the window must then not spin the
// CPU (minimised; on a compositor with no output at all); the compositor going away ends the
// run with a clear message and an exit status below 128 (not a signal's); the output's scale
// makes the framebuffer and the overlay HiDPI.
#include <signal.h>

#include <chrono>
#include <thread>

#include "support/sanitizer_allowance.hpp"
#include "wayland_fixture.hpp"

namespace fs = std::filesystem;
namespace t = crystals::test;

namespace {

// The share of one core that `pid` used over `seconds` of wall time.
double coreShare(pid_t pid, double seconds) {
    const double before = t::cpuSeconds(pid);
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    return (t::cpuSeconds(pid) - before) / seconds;
}

// The parameter: --vsync on (FIFO: Mesa waits for the frame callback) or off (MAILBOX: it
// does not, and the loop must notice by itself).
class WaylandRules : public t::WaylandTest, public testing::WithParamInterface<std::string> {
  protected:
    std::vector<std::string> vsync(std::vector<std::string> args) const {
        args.insert(args.begin(), {"--vsync", GetParam(), "--size", "480x270"});
        return args;
    }
    // Starts crystals with `args`, waits for its first screenshot, then measures its CPU
    // over two seconds once a second has passed; the process is left running, and must still
    // run then: a loop that draws unseen frames at full speed would have played its script
    // (600 ticks, 10 s when paced at 60 Hz) to the end instead.
    double cpuWhileUnseen(const fs::path& dir, const std::vector<std::string>& args, pid_t& pid) {
        pid = t::spawn(program(vsync(args)), options(dir));
        EXPECT_TRUE(t::logShows(dir / "log.txt", "screenshot: wrote", 1))
            << t::readFile(dir / "log.txt");
        std::this_thread::sleep_for(std::chrono::seconds(1));
        const double share = coreShare(pid, 2.0);
        EXPECT_FALSE(t::waitFor(pid, 0.0).has_value())
            << "the script ran to its end unseen: " << t::readFile(dir / "log.txt");
        return share;
    }

    // Without vsync the script's Escape ends the unseen run cleanly. With it, Mesa's FIFO
    // present blocks until the callback that never comes (no CPU, no events): stopped here.
    void endsOnItsScript(const fs::path& dir, pid_t pid) {
        if (GetParam() == "on") {
            t::stop(pid);
            return;
        }
        const auto status = t::waitFor(pid, 60.0);
        if (!status) t::kill(pid);
        const std::string log = t::readFile(dir / "log.txt");
        ASSERT_TRUE(status.has_value()) << "the script's Escape did not end it: " << log;
        EXPECT_EQ(*status, 0) << log;
        EXPECT_EQ(log.find("[warning]"), std::string::npos) << log;
    }
};

// Minimised (xdg_toplevel.set_minimized; Weston's shell takes the view off its output): no
// frame callbacks. Without vsync the loop stops drawing, and the script's Escape still ends it.
TEST_P(WaylandRules, MinimisedWindowDoesNotSpin) {
    startWeston();
    if (IsSkipped()) return;
    const fs::path dir = workDir("minimised");
    pid_t pid = -1;
    const double share = cpuWhileUnseen(dir, {"--script", "P@20,iconify@21,Escape@600"}, pid);
    EXPECT_LT(share, 0.3 * t::kSanitizerAllowance)
        << "of a core while minimised: " << t::readFile(dir / "log.txt");
    endsOnItsScript(dir, pid);
}

// A compositor with no output: the surface is on none and never gets a frame callback.
TEST_P(WaylandRules, WindowOnNoOutputDoesNotSpin) {
    startWeston({.outputs = false});
    if (IsSkipped()) return;
    const fs::path dir = workDir("no_output");
    pid_t pid = -1;
    const double share = cpuWhileUnseen(dir, {"--script", "P@0,Escape@600"}, pid);
    EXPECT_LT(share, 0.3 * t::kSanitizerAllowance)
        << "of a core on no output: " << t::readFile(dir / "log.txt");
    endsOnItsScript(dir, pid);
}

// The compositor killed under a running window: a clear error, an exit status below 128.
TEST_P(WaylandRules, CompositorGoingAwayEndsTheRunClearly) {
    startWeston();
    if (IsSkipped()) return;
    const fs::path dir = workDir("compositor_gone");
    const pid_t pid = t::spawn(program(vsync({"--script", "P@5"})), options(dir));
    const bool drawn = t::logShows(dir / "log.txt", "screenshot: wrote", 1);
    weston().kill(SIGKILL);
    const auto status = t::waitFor(pid, 20.0);
    if (!status) t::kill(pid);
    const std::string log = t::readFile(dir / "log.txt");
    ASSERT_TRUE(drawn) << log;
    ASSERT_TRUE(status.has_value()) << "still running without its compositor: " << log;
    EXPECT_GT(*status, 0) << log;
    EXPECT_LT(*status, 128) << log;
    EXPECT_NE(log.find("[error] the connection to the Wayland compositor was lost"),
              std::string::npos)
        << log;
}

INSTANTIATE_TEST_SUITE_P(Vsync, WaylandRules, testing::Values("on", "off"),
                         [](const testing::TestParamInfo<std::string>& info) {
                             return info.param;
                         });

// An output of scale 2: GLFW sets the surface's buffer scale, the framebuffer is twice the
// window's size, the overlay's panel is at scale 2, and the frame is the headless one.
class WaylandScale : public t::WaylandTest {};
TEST_F(WaylandScale, HiDpiScaleComesFromTheOutput) {
    startWeston({.scale = 2});
    if (IsSkipped()) return;
    const auto r =
        run("hidpi", {"--size", "480x270", "--overlay", "--script", "Tab@20,P@21,Escape@22"});
    expectClean(r);
    EXPECT_NE(r.log.find("overlay: scale 2.00 in 960x540"), std::string::npos) << r.log;
    ASSERT_EQ(r.shots.size(), 1u) << r.log;
    expectMatch(r.shots[0], headless("hidpi_headless", {"--size", "960x540"}), "hidpi");
}

}  // namespace
