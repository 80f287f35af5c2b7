cmake_minimum_required(VERSION 3.25)
project(crystals VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(CRYSTALS_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(CRYSTALS_BUILD_TESTS "Build the test suite" ON)
# The libFuzzer targets (tests/fuzz): needs clang and implies the sanitizers. The preset
# `sanitize` turns both on, so one clang tree holds the sanitized renderer, its tests and the
# fuzz targets.
option(CRYSTALS_FUZZ "Build the libFuzzer targets (clang, with ASan and UBSan)" OFF)

# Every first-party target links this: warnings are errors, sanitizers when asked.
add_library(crystals_options INTERFACE)
# Vulkan structs are filled in place from `{VK_STRUCTURE_TYPE_X}`, the rest zeroed on purpose:
# that idiom is what -Wmissing-field-initializers (part of -Wextra) would flag.
target_compile_options(crystals_options INTERFACE -Wall -Wextra -Werror -Wno-missing-field-initializers)
if(CRYSTALS_SANITIZE OR CRYSTALS_FUZZ)
  target_compile_options(crystals_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                    -fno-sanitize-recover=undefined)
  target_link_options(crystals_options INTERFACE -fsanitize=address,undefined)
endif()
if(CRYSTALS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CRYSTALS_FUZZ needs clang (libFuzzer): configure with the preset `sanitize`")
  endif()
  # tests/fuzz adds libFuzzer's coverage to the parsers' libraries only, and its main to the
  # fuzz_* programs.
  add_custom_target(fuzz_targets)
endif()

find_package(Threads REQUIRED)
find_package(Vulkan REQUIRED)
find_package(glslang REQUIRED)
find_package(SPIRV-Tools REQUIRED)  # glsl_compiler's spirvProblem (spirv-tools)
find_package(glm REQUIRED)
find_package(glfw3 REQUIRED)
find_package(X11 REQUIRED)  # present/x11_image_present.cpp (libx11-dev)
if(NOT X11_Xext_FOUND OR NOT X11_XShm_FOUND)  # present/x11_shm_images.cpp: MIT-SHM
  message(FATAL_ERROR "libXext and X11/extensions/XShm.h not found: install libxext-dev")
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)  # engine/io/image_decode.cpp (libspng-dev)
# engine/io (libdeflate-dev): SIMD CRC-32 and Adler-32 for the PNG frames (png_encode, zlib_literals)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# engine/present/wayland_frames.cpp (libwayland-dev): frame callbacks of a Wayland window
pkg_check_modules(WAYLAND_CLIENT REQUIRED IMPORTED_TARGET wayland-client)
# Dear ImGui (libimgui-dev): the overlay (render/passes/overlay_pass, app/overlay/overlay_panel). Its headers
# are third-party: SYSTEM, so that our warnings do not apply to them.
pkg_check_modules(IMGUI REQUIRED imgui)
add_library(imgui INTERFACE)
target_include_directories(imgui SYSTEM INTERFACE ${IMGUI_INCLUDE_DIRS})
target_link_libraries(imgui INTERFACE ${IMGUI_LINK_LIBRARIES})

# stb ships headers only, without a CMake config: wrap them in a SYSTEM target.
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
add_library(stb INTERFACE)
target_include_directories(stb SYSTEM INTERFACE ${STB_INCLUDE_DIR})

# volk (Debian libvulkan-volk-dev) ships volk.h and volk.c, without a CMake config: its source
# is built here, as C, without our warnings. It opens the Vulkan loader at run time.
find_path(VOLK_INCLUDE_DIR volk.h REQUIRED)
find_file(VOLK_SOURCE volk.c PATHS ${VOLK_INCLUDE_DIR} NO_DEFAULT_PATH REQUIRED)
enable_language(C)
add_library(volk STATIC ${VOLK_SOURCE})
target_include_directories(volk SYSTEM PUBLIC ${VOLK_INCLUDE_DIR})
target_compile_definitions(volk PUBLIC VK_NO_PROTOTYPES)
target_link_libraries(volk PUBLIC Vulkan::Headers ${CMAKE_DL_LIBS})

include(cmake/EngineLayers.cmake)
include(cmake/ResgenArchive.cmake)
include(cmake/Testing.cmake)
enable_testing()

# scripts/test builds this under the preset `sanitize`: every test labelled asan (the unit
# tests, the golden and window tests with the program they run).
add_custom_target(asan_tests)

add_subdirectory(resgen)
add_subdirectory(shaders)
add_subdirectory(assets)
add_subdirectory(engine)
# After the programs (it installs them), before the tests (tests/package needs HELP2MAN).
include(cmake/Packaging.cmake)
if(CRYSTALS_BUILD_TESTS)
  # What only the tests use (scripts/lib/common.sh's CRYSTALS_TEST_PACKAGES): not needed to
  # build the demo.
  find_package(tinyobjloader REQUIRED)
  find_package(GTest REQUIRED)
  find_package(ZLIB REQUIRED)
  add_subdirectory(tests)
endif()
