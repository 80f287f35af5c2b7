// The window resized, minimised and fullscreen, by --script and by options; each test once per
// presentation (window_test.cpp).
#include "window_fixture.hpp"

namespace {

using namespace window_tests;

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

}  // namespace
