# The built-in programs (shaders/): the engine's pipelines for each on lavapipe, under the
# validation layer. Not under ASAN: the drivers are not built for it.
crystals_add_gtest(shaders_pipeline_test SOURCES pipeline_test.cpp LIBS crystals_render LABELS vulkan)
target_include_directories(shaders_pipeline_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/temp_dir.hpp
target_compile_definitions(shaders_pipeline_test PRIVATE
                           CRYSTALS_SHADER_SOURCE_DIR="${CRYSTALS_SHADER_SOURCE_DIR}")
