# Window tests: unit tests of the input mapping and the --script option (no GPU, no display),
# and the real window on Xvfb and lavapipe, driven by --script, xdotool and a WM_DELETE_WINDOW
# sender, read back by a window grabber. The display tests start their own Xvfb when DISPLAY is unset.
crystals_add_gtest(window_input_test SOURCES input_test.cpp LIBS crystals_app glfw ASAN)
crystals_add_gtest(window_script_options_test SOURCES script_options_test.cpp LIBS crystals_app
                   ASAN)
# The X11 presenter without Vulkan: a GLFW window on Xvfb, read back from the server.
crystals_add_gtest(window_x11_present_test
                   SOURCES x11_present_test.cpp test_display.cpp
                   LIBS crystals_present crystals_test_process glfw X11::X11 LABELS window ASAN)

add_executable(x11_close x11_close.cpp)
target_link_libraries(x11_close PRIVATE crystals_options X11::X11)
add_executable(x11_grab x11_grab.cpp)
target_link_libraries(x11_grab PRIVATE crystals_options X11::X11)
# What `xrdb -merge` does, without x11-xserver-utils: X resources (Xft.dpi) for a display.
add_executable(x11_resources x11_resources.cpp)
target_link_libraries(x11_resources PRIVATE crystals_options X11::X11)

add_executable(window_test window_test.cpp window_frames_test.cpp window_sizes_test.cpp
                           window_x11_input_test.cpp window_overlay_test.cpp
                           window_options_test.cpp test_display.cpp)
target_link_libraries(window_test PRIVATE crystals_options crystals_test_support
                                          crystals_test_process GTest::gtest)
target_compile_definitions(window_test PRIVATE CRYSTALS_BIN="$<TARGET_FILE:crystals>"
                                               CRYSTALS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/render/goldens"
                                               X11_CLOSE_BIN="$<TARGET_FILE:x11_close>"
                                               X11_GRAB_BIN="$<TARGET_FILE:x11_grab>")
add_dependencies(window_test crystals x11_close x11_grab)
# One ctest test per case, each on a private Xvfb of its own (DISPLAY unset: TestDisplay starts
# one), so that they run beside each other and beside the other tests: on the shared display
# they had to run alone, one program of 40 cases (xdotool's keys and pointer, the focus). Under
# the sanitizers, the swapchain's cases only (the suite's 15 minutes): the X11 presenter
# (present/x11_image_present) is sanitized by window_x11_present_test, but the frames in flight
# of that path (present/x11_frames) only in release.
include(GoogleTest)
set(window_test_filter *)
if(CRYSTALS_SANITIZE)
  set(window_test_filter -*/x11)
endif()
gtest_discover_tests(window_test DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 120 TEST_PREFIX window_test.
                     TEST_FILTER ${window_test_filter} EXTRA_ARGS --gtest_brief=1
                     PROPERTIES TIMEOUT 300 ENVIRONMENT_MODIFICATION DISPLAY=unset:
                                WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# X11 images through MIT-SHM and, forced by CRYSTALS_X11_SHM=0, through XPutImage: the same
# screen, read from the server by x11_grab.
add_executable(window_x11_shm_test x11_shm_window_test.cpp test_display.cpp)
target_link_libraries(window_x11_shm_test PRIVATE crystals_options crystals_test_support
                                                  crystals_test_process GTest::gtest)
target_compile_definitions(window_x11_shm_test PRIVATE CRYSTALS_BIN="$<TARGET_FILE:crystals>"
                                                       X11_GRAB_BIN="$<TARGET_FILE:x11_grab>")
add_dependencies(window_x11_shm_test crystals x11_grab)
add_test(NAME window_x11_shm_test COMMAND window_x11_shm_test --gtest_brief=1)
set_tests_properties(window_x11_shm_test PROPERTIES LABELS "window;render" TIMEOUT 300
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} RUN_SERIAL TRUE)

# A minimised window needs a window manager: twm on a private Xvfb.
# crystals_core: managed_display.hpp's NonMovable.
crystals_add_gtest(window_minimise_test SOURCES minimise_test.cpp managed_display.cpp test_display.cpp
                   LIBS crystals_test_process X11::X11 crystals_core RUNS crystals
                   LABELS window render TIMEOUT 300 PROPERTIES RUN_SERIAL TRUE)

# The overlay's panel at a content scale of 2 (Xft.dpi on a private Xvfb) and after a resize.
crystals_add_gtest(window_overlay_scale_test SOURCES overlay_scale_test.cpp test_display.cpp
                   LIBS crystals_test_support crystals_test_process RUNS crystals x11_resources
                   LABELS window render TIMEOUT 300 PROPERTIES RUN_SERIAL TRUE)

# Under the sanitizers too (preset sanitize, label asan): every window test, with the allowance
# of tests/support/sanitizer_allowance.hpp for exits and a paused window's CPU.
foreach(test window_test window_minimise_test window_overlay_scale_test)
  if(CRYSTALS_SANITIZE)
    target_compile_definitions(${test} PRIVATE CRYSTALS_SANITIZED=1)
  endif()
endforeach()
crystals_run_under_sanitizers(window_test DISCOVERED window render)
crystals_run_under_sanitizers(window_minimise_test TESTS window_minimise_test)
crystals_run_under_sanitizers(window_overlay_scale_test TESTS window_overlay_scale_test)
