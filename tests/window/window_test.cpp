// The real window on Xvfb and lavapipe, every run under --validate (any validation message
// makes the program exit 3), each test once per presentation: the Vulkan swapchain, and X11
// images (what --present auto picks for lavapipe on Xvfb, a server without DRI3). Input comes
// through --script, which feeds the handlers the GLFW callbacks call, frame k at k/60 s as
// headless, so window screenshots can be compared with headless renders of the same frame; one test
// drives the window through X itself (xdotool keys and resize, a WM_DELETE_WINDOW close,
// x11_grab's read of the window's pixels).
// This file: the presentations every Window test runs under, and the display they share. The
// tests are in window_*_test.cpp, their runs and fixtures in window_fixture.hpp.
#include "window_fixture.hpp"

using window_tests::Window;

INSTANTIATE_TEST_SUITE_P(Present, Window, testing::Values("swapchain", "x11"),
                         [](const testing::TestParamInfo<std::string>& info) {
                             return info.param;
                         });

int main(int argc, char** argv) {
    testing::InitGoogleTest(&argc, argv);
    crystals::test::TestDisplay display;  // $DISPLAY, or a private Xvfb while the tests run
    return RUN_ALL_TESTS();
}
