crystals_add_layer(scene
  SOURCES animation.cpp camera.cpp obj_mesh.cpp
  LAYERS core
  PUBLIC_LIBS glm::glm)
target_compile_definitions(crystals_scene PUBLIC GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
