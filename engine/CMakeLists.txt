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
target_link_libraries(crystals_base PUBLIC crystals_options glm::glm PRIVATE stb)
target_compile_definitions(crystals_base PUBLIC GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
