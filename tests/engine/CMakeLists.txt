# Unit tests of the engine's GPU-free modules: one executable per module, each linking the
# layer it tests; all run again under ASan.
foreach(module_layer options:app animation:scene matrices:scene camera:scene png:io log:core)
  string(REPLACE ":" ";" pair ${module_layer})
  list(GET pair 0 module)
  list(GET pair 1 layer)
  crystals_add_gtest(engine_${module}_test SOURCES test_${module}.cpp LIBS crystals_${layer} stb ASAN)
endforeach()
crystals_add_gtest(engine_image_compare_test SOURCES test_image_compare.cpp
                   LIBS crystals_test_support ASAN)
