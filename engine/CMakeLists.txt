# The engine: crystals_base holds what needs no GPU (log, options, PNG output, scene maths) and
# is unit-tested alone; the Vulkan layers and the program come on top.
add_library(crystals_base STATIC
  core/log.cpp
  app/options.cpp
  io/png.cpp
  scene/animation.cpp
  scene/camera.cpp
)
target_include_directories(crystals_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crystals_base PUBLIC crystals_options glm::glm PRIVATE stb ZLIB::ZLIB)
target_compile_definitions(crystals_base PUBLIC GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)

# The renderer: Vulkan concerns (vk/), render passes and draws (render/), assets and meshes.
# volk opens the loader at run time (vk/loader.cpp), so nothing links libvulkan itself.
add_library(crystals_engine STATIC
  assets/asset_source.cpp
  io/image_decode.cpp
  scene/obj_mesh.cpp
  vk/loader.cpp
  vk/check.cpp
  vk/instance.cpp
  vk/physical_device.cpp
  vk/device.cpp
  vk/memory.cpp
  vk/commands.cpp
  vk/sync.cpp
  vk/pipeline.cpp
  vk/sampler.cpp
  render/program.cpp
  render/uniforms.cpp
  render/uniform_ring.cpp
  render/descriptors.cpp
  render/mesh_buffers.cpp
  render/cubemap.cpp
  render/targets.cpp
  render/scene_pass.cpp
  render/scene_draws.cpp
  render/post_chain.cpp
  render/effect_loader.cpp
  io/file_watch.cpp
  render/renderer.cpp
  render/readback.cpp
  app/simulation.cpp
  app/headless.cpp
  vk/swapchain.cpp
  render/present.cpp
  render/present_x11.cpp
  window/window.cpp
  window/input.cpp
  window/x11_image_present.cpp
  app/window_app.cpp
)
target_link_libraries(crystals_engine
  PUBLIC crystals_base res glsl_compiler volk Vulkan::Headers Threads::Threads ${CMAKE_DL_LIBS}
  PRIVATE stb tinyobjloader::tinyobjloader glfw X11::X11)
target_compile_definitions(crystals_engine PUBLIC VK_NO_PROTOTYPES)
resgen_add_archive(crystals_engine NAME crystals_assets BASE_DIR ${CMAKE_BINARY_DIR}/archive
  FILES ${CRYSTALS_ASSET_FILES} ${CRYSTALS_PROGRAM_FILES} ${CRYSTALS_SOURCE_FILES}
  DEPENDS crystals_generated_assets crystals_programs)

add_executable(crystals app/main.cpp)
target_link_libraries(crystals PRIVATE crystals_engine)
target_compile_definitions(crystals PRIVATE CRYSTALS_VERSION="${PROJECT_VERSION}")
