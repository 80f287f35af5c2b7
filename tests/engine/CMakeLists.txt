# Unit tests of crystals_base (no GPU): one executable per module, all run again under ASan.
foreach(module options animation matrices camera png log)
  crystals_add_gtest(engine_${module}_test SOURCES test_${module}.cpp LIBS crystals_base stb ASAN)
endforeach()
target_include_directories(engine_png_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/temp_dir.hpp
crystals_add_gtest(engine_image_compare_test SOURCES test_image_compare.cpp
                   LIBS crystals_test_support crystals_base ASAN)
target_compile_definitions(engine_image_compare_test PRIVATE
                           CRYSTALS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/render/goldens")
