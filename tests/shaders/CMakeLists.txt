# Tests of the GLSL compiler library, its reflection format, glslbake and the built-in programs.
include_directories(${PROJECT_SOURCE_DIR}/tests)  # support/temp_dir.hpp
find_program(SPIRV_VAL_EXECUTABLE spirv-val REQUIRED)
find_program(SPIRV_DIS_EXECUTABLE spirv-dis REQUIRED)

set(shader_test_definitions
    CRYSTALS_SHADER_SOURCE_DIR="${CRYSTALS_SHADER_SOURCE_DIR}"
    SPIRV_VAL_EXECUTABLE="${SPIRV_VAL_EXECUTABLE}" SPIRV_DIS_EXECUTABLE="${SPIRV_DIS_EXECUTABLE}")

crystals_add_gtest(shaders_compile_test SOURCES compile_test.cpp support.cpp LIBS crystals_glsl
                   crystals_test_process ASAN)
target_compile_definitions(shaders_compile_test PRIVATE ${shader_test_definitions})

crystals_add_gtest(shaders_reflection_text_test SOURCES reflection_text_test.cpp support.cpp LIBS
                   crystals_glsl crystals_test_process ASAN)
target_compile_definitions(shaders_reflection_text_test PRIVATE ${shader_test_definitions})

crystals_add_gtest(shaders_reflection_check_test SOURCES reflection_check_test.cpp support.cpp
                   LIBS crystals_glsl crystals_test_process ASAN)
target_compile_definitions(shaders_reflection_check_test PRIVATE ${shader_test_definitions})

crystals_add_gtest(shaders_glslbake_test SOURCES glslbake_test.cpp support.cpp LIBS crystals_glsl
                   crystals_test_process)
target_compile_definitions(shaders_glslbake_test PRIVATE ${shader_test_definitions}
                                                         GLSLBAKE_EXECUTABLE="$<TARGET_FILE:glslbake>")
add_dependencies(shaders_glslbake_test glslbake)

# The programs the build baked (the files the engine embeds) are checked too.
string(REPLACE ";" "," program_files "${CRYSTALS_PROGRAM_FILES}")
target_compile_definitions(shaders_glslbake_test PRIVATE CRYSTALS_ARCHIVE_DIR="${CMAKE_BINARY_DIR}/archive"
                                                         CRYSTALS_PROGRAM_FILES="${program_files}")
add_dependencies(shaders_glslbake_test crystals_programs)

# The engine's pipelines for the built-in programs on lavapipe, under the validation layer. Not
# under ASAN: the drivers are not built for it.
crystals_add_gtest(shaders_pipeline_test SOURCES pipeline_test.cpp LIBS crystals_render LABELS vulkan)
target_compile_definitions(shaders_pipeline_test PRIVATE ${shader_test_definitions})
