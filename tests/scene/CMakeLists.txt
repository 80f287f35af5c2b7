# Unit tests of the scene layer (engine/scene): animations, model matrices, the camera.
foreach(module animation matrices camera)
  crystals_add_gtest(scene_${module}_test SOURCES ${module}_test.cpp LIBS crystals_scene ASAN)
endforeach()
