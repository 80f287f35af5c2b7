# The window on Wayland: the crystals binary on a headless Weston (10 or 14) that each test
# starts and stops, with a GLFW that has Wayland: GLFW 3.4's libglfw3 as installed (Debian 13),
# or on GLFW 3.3 (Debian 12) Debian's Wayland build (libglfw3-wayland, unpacked into the build
# tree by scripts/lib/common.sh's crystals_fetch_wayland_glfw, never installed: it conflicts
# with libglfw3). Release only (label wayland): each test starts a compositor and programs.
if(glfw3_VERSION VERSION_GREATER_EQUAL 3.4)
  set(wayland_glfw_default "")
else()
  set(wayland_glfw_default "${PROJECT_SOURCE_DIR}/build/wayland-glfw/lib")
endif()
set(CRYSTALS_WAYLAND_GLFW "${wayland_glfw_default}" CACHE PATH
    "Folder holding the Wayland build of libglfw.so.3 for tests/wayland (empty: the installed GLFW 3.4)")
add_executable(wayland_test wayland_test.cpp wayland_rules_test.cpp wayland_fixture.cpp
                            weston_session.cpp screen_search.cpp
                            ../window/test_display.cpp)
target_link_libraries(wayland_test PRIVATE crystals_options crystals_test_support
                                           crystals_test_process GTest::gtest_main)
# GLFW 3.4 needs a compositor with a seat (weston_session.cpp): Weston's x11 back end on Xvfb.
if(glfw3_VERSION VERSION_GREATER_EQUAL 3.4)
  target_compile_definitions(wayland_test PRIVATE CRYSTALS_WAYLAND_NEEDS_A_SEAT=1)
else()
  target_compile_definitions(wayland_test PRIVATE CRYSTALS_WAYLAND_NEEDS_A_SEAT=0)
endif()
target_compile_definitions(wayland_test PRIVATE CRYSTALS_BIN="$<TARGET_FILE:crystals>"
                                                CRYSTALS_WAYLAND_GLFW="${CRYSTALS_WAYLAND_GLFW}")
add_dependencies(wayland_test crystals)
# One ctest test per case, so that the cases (each a compositor of its own) run beside each
# other and beside the other tests.
if(NOT CRYSTALS_SANITIZE)
  include(GoogleTest)
  gtest_discover_tests(wayland_test DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 120 TEST_PREFIX wayland_test.
                       EXTRA_ARGS --gtest_brief=1
                       PROPERTIES LABELS wayland TIMEOUT 300
                                  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
