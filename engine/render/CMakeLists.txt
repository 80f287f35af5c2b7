crystals_add_layer(render
  SOURCES
    builtin_effects.cpp
    chain_edit.cpp
    program.cpp
    program_limits.cpp
    uniforms.cpp
    effect_uniforms.cpp
    uniform_ring.cpp
    descriptors.cpp
    mesh_buffers.cpp
    cubemap.cpp
    targets.cpp
    scene_pass.cpp
    sky_cache.cpp
    device_limits.cpp
    scene_draws.cpp
    post_chain.cpp
    overlay_pass.cpp
    color_pass.cpp
    background_compile.cpp
    effect_loader.cpp
    renderer.cpp
    frame_ring.cpp
    frame_slot.cpp
    screenshot_pixels.cpp
    readback.cpp
    present.cpp
  LAYERS core glsl vk scene io assets
  PUBLIC_LIBS imgui)

# The built-in effects' names, from the one list that bakes them (shaders/CMakeLists.txt).
list(TRANSFORM CRYSTALS_BUILTIN_EFFECTS REPLACE "(.+)" "\"\\1\"," OUTPUT_VARIABLE quoted)
list(JOIN quoted " " builtin_effects)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_effects.inc
     CONTENT "${builtin_effects}\n")
target_include_directories(crystals_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
