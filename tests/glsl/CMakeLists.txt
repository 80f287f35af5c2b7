# Tests of the GLSL compiler library (engine/glsl) and its reflection format. Their support (files,
# spirv-val and spirv-dis, SPIR-V text) is shared with the glslbake tool's tests.
find_program(SPIRV_VAL_EXECUTABLE spirv-val REQUIRED)
find_program(SPIRV_DIS_EXECUTABLE spirv-dis REQUIRED)

add_library(glsl_test_support STATIC support.cpp)
target_link_libraries(glsl_test_support PUBLIC crystals_options crystals_glsl crystals_test_process)
target_include_directories(glsl_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}  # support.hpp
                                                    ${PROJECT_SOURCE_DIR}/tests)  # support/
target_compile_definitions(glsl_test_support PUBLIC
    CRYSTALS_SHADER_SOURCE_DIR="${CRYSTALS_SHADER_SOURCE_DIR}"
    SPIRV_VAL_EXECUTABLE="${SPIRV_VAL_EXECUTABLE}" SPIRV_DIS_EXECUTABLE="${SPIRV_DIS_EXECUTABLE}")

foreach(module compile compile_errors varyings uniforms spirv_problem layout bindings_and_locations
               reflection_text reflection_check)
  crystals_add_gtest(glsl_${module}_test SOURCES ${module}_test.cpp LIBS glsl_test_support ASAN)
endforeach()
