crystals_add_layer(render
  SOURCES
    programs/builtin_effects.cpp
    programs/chain_edit.cpp
    programs/gpu_program.cpp
    programs/program_limits.cpp
    programs/uniforms.cpp
    programs/effect_uniforms.cpp
    uniform_ring.cpp
    descriptors.cpp
    mesh_buffers.cpp
    cubemap.cpp
    host_sky.cpp
    passes/host_sky_frames.cpp
    targets.cpp
    passes/scene_pass.cpp
    passes/sky_cache.cpp
    device_limits.cpp
    passes/scene_draws.cpp
    passes/post_chain.cpp
    passes/overlay_pass.cpp
    passes/color_pass.cpp
    programs/background_compile.cpp
    programs/program_loader.cpp
    renderer.cpp
    frame_ring.cpp
    frame_slot.cpp
    screenshot_pixels.cpp
    offscreen_frames.cpp
  LAYERS core files res glsl vk scene io assets
  PUBLIC_LIBS imgui)

# The built-in effects' names, from the one list that bakes them (shaders/CMakeLists.txt).
list(TRANSFORM CRYSTALS_BUILTIN_EFFECTS REPLACE "(.+)" "\"\\1\"," OUTPUT_VARIABLE quoted)
list(JOIN quoted " " builtin_effects)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_effects.inc
     CONTENT "${builtin_effects}\n")
target_include_directories(crystals_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
