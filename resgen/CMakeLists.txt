# The RES archive library (shared by the engine, the tool and the tests) and the resgen tool.
add_library(res STATIC
  src/archive.cpp
  src/crc32c.cpp
  src/io.cpp
  src/mapped_file.cpp
  src/text.cpp
  src/writer.cpp)
target_include_directories(res PUBLIC include PRIVATE src)
target_link_libraries(res PRIVATE crystals_options Threads::Threads)
target_compile_features(res PUBLIC cxx_std_20)

add_executable(resgen
  tool/main.cpp
  tool/cmd_pack.cpp
  tool/cmd_read.cpp
  tool/cmd_unpack.cpp
  tool/unpack_tree.cpp
  tool/entry_copy.cpp
  tool/output.cpp)
target_link_libraries(resgen PRIVATE res crystals_options)

# resgen bake compiles GL programs (the GLSL compiler from shaders/), with the engine's
# full-screen vertex stage embedded as its default --vert.
target_sources(resgen PRIVATE tool/cmd_bake.cpp)
target_link_libraries(resgen PRIVATE glsl_compiler)
set(fullscreen_vert ${CMAKE_SOURCE_DIR}/shaders/post/fullscreen.vert)
file(READ ${fullscreen_vert} CRYSTALS_FULLSCREEN_VERT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${fullscreen_vert})
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/fullscreen_vert.hpp @ONLY CONTENT [[
// Generated from shaders/post/fullscreen.vert by resgen/CMakeLists.txt: do not edit.
#pragma once
#include <string_view>
inline constexpr std::string_view kFullscreenVertPath = "sources/post/fullscreen.vert";
inline constexpr std::string_view kFullscreenVertSource = R"crystals_glsl(@CRYSTALS_FULLSCREEN_VERT@)crystals_glsl";
]])
target_include_directories(resgen PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# Invoked as resread, the tool is the 2014 extract mode: a symlink next to the binary.
add_custom_command(TARGET resgen POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE_NAME:resgen> $<TARGET_FILE_DIR:resgen>/resread
  VERBATIM)
