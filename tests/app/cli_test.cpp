// The crystals program's bad inputs and its contract on the command line: each error names
// the option, file or entry at fault and exits non-zero, before any rendering when it can.
// Each test runs the program in a temporary folder of its own (kept when the test fails).
#include "cli_fixture.hpp"

namespace {

using namespace cli_tests;

TEST_F(Cli, UnknownOptionIsAUsageError) {
    expectExit(run({"--bogus"}), 2, {"--bogus"});
}

// A value out of range of what exists (an effect's name, a device's index or largest size) is
// a usage error, exit 2, as the man page gives it.
TEST_F(Cli, UnknownEffectListsTheValidOnes) {
    expectExit(headless({"--effects", "sepia"}), 2, {"sepia", "invert", "blur"});
}

TEST_F(Cli, ZeroSizeIsAUsageError) {
    expectExit(run({"--headless", "--size", "0x0"}), 2, {"--size"});
}

TEST_F(Cli, UnwritableOutputFailsBeforeRendering) {
    auto r = headless({"-l", "0", "--out", "/nonexistent-folder/x.png"});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "/nonexistent-folder/x.png");
    EXPECT_EQ(r.output.find("device:"), std::string::npos) << "a device was created: " << r.output;
}

// -l N shows level N and the more severe ones: the default 1 (info) shows the device and the
// result, 2 (normal) the result without the details, 3 (warning) neither.
TEST_F(Cli, HigherLogLevelsShowLess) {
    const std::string out = (work() / "levels.png").string();
    const auto one = headless({"--out", out});
    ASSERT_EQ(one.status, 0) << one.output;
    EXPECT_CONTAINS(one.output, "[info] device: ");
    EXPECT_CONTAINS(one.output, "[normal] wrote " + out);
    const auto two = headless({"-l", "2", "--out", out});
    ASSERT_EQ(two.status, 0) << two.output;
    EXPECT_EQ(two.output.find("[info]"), std::string::npos) << two.output;
    EXPECT_CONTAINS(two.output, "[normal] wrote " + out);
    const auto three = headless({"-l", "3", "--out", out});
    ASSERT_EQ(three.status, 0) << three.output;
    EXPECT_EQ(three.output.find("wrote"), std::string::npos) << three.output;
}

// The window's own options do nothing off screen, and the run says so (scripts/run passes the
// same options to its headless fallback, so they are not an error).
TEST_F(Cli, WindowOptionsOffScreenAreNamedAsIgnored) {
    const fs::path out = work() / "window-options.png";
    const auto r = headless({"-f", "--vsync", "off", "--present", "x11", "--out", out.string()});
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output,
                    "[warning] -f, --vsync, --present: for the window; ignored off screen");
    EXPECT_TRUE(fs::exists(out));
    EXPECT_EQ(headless({"--out", out.string()}).output.find("[warning]"), std::string::npos);
}

TEST_F(Cli, WithoutDisplayTheWindowSaysSoAndHowToRenderHeadless) {
    expectExit(run({}, {{"DISPLAY", std::nullopt}, {"WAYLAND_DISPLAY", std::nullopt}}), 4,
               {"no display", "--headless"});
}

TEST_F(Cli, CameraStraightDownRendersAPicture) {
    const fs::path out = work() / "down.png";
    const auto r = headless({"--camera", "0,3,0:0,-1,0", "--out", out.string()});
    ASSERT_EQ(r.status, 0) << r.output;
    const crystals::test::Image image = crystals::test::loadPng(out);
    int lit = 0;
    for (size_t i = 0; i < image.rgba.size(); i += 4)
        if (image.rgba[i] + image.rgba[i + 1] + image.rgba[i + 2] > 30) ++lit;
    EXPECT_GT(lit, static_cast<int>(image.width * image.height / 10)) << "black";
}

TEST_F(Cli, CameraDirectionTooShortToNormaliseIsAUsageError) {
    expectExit(headless({"--camera", "0,0,5:1e-30,0,0", "--out", (work() / "t.png").string()}), 2,
               {"--camera", "1e-30,0,0"});
}

}  // namespace
