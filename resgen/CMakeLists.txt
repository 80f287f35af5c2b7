# The resgen tool: packs, lists, extracts, unpacks, verifies and bakes RES archives. The archive
# format itself is the engine layer `res` (engine/res/), the GLSL compiler `glsl` (engine/glsl/).
add_executable(resgen
  main.cpp
  cmd_pack.cpp
  cmd_read.cpp
  cmd_unpack.cpp
  unpack_tree.cpp
  entry_copy.cpp
  output.cpp)
crystals_use_layers(resgen LAYERS core files res)
target_link_libraries(resgen PRIVATE crystals_options)
target_compile_definitions(resgen PRIVATE CRYSTALS_VERSION="${PROJECT_VERSION}")

# resgen bake compiles GL programs (the baker, engine/bake/, glslbake's too), with the engine's
# full-screen vertex stage embedded as its default --vert.
target_sources(resgen PRIVATE cmd_bake.cpp)
crystals_use_layers(resgen LAYERS glsl bake)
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
