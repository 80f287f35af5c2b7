# Unit tests of the engine's GPU-free modules: one executable per module, each linking the
# layer it tests; all run again under ASan.
foreach(module_layer options:app overlay_data:app overlay_text_runs:app chain_edit:render animation:scene matrices:scene
                     camera:scene png:io image_rows:io deflate:io log:core)
  string(REPLACE ":" ";" pair ${module_layer})
  list(GET pair 0 module)
  list(GET pair 1 layer)
  crystals_add_gtest(engine_${module}_test SOURCES test_${module}.cpp LIBS crystals_${layer} stb ASAN)
endforeach()
target_include_directories(engine_png_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/temp_dir.hpp
crystals_add_gtest(engine_image_compare_test SOURCES test_image_compare.cpp
                   LIBS crystals_test_support ASAN)
target_compile_definitions(engine_image_compare_test PRIVATE
                           CRYSTALS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/render/goldens")
target_link_libraries(engine_deflate_test PRIVATE ZLIB::ZLIB)  # zlib inflates what we deflate
