# User effects (--effect), hot reload, baked effects (resgen bake): the real crystals binary on
# lavapipe under validation, checked against CPU references of a --effects none render.
add_executable(effects_user_test user_effects_test.cpp hot_reload_test.cpp slow_compile_reload_test.cpp
                                 program_checks_test.cpp
                                 effect_limits_test.cpp asset_limits_test.cpp vertex_stage_test.cpp
                                 uniform_option_test.cpp
                                 effects_support.cpp
                                 ${CMAKE_SOURCE_DIR}/tests/render/headless_run.cpp)
target_include_directories(effects_user_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/render)
target_link_libraries(effects_user_test PRIVATE crystals_options crystals_test_support
                                                crystals_test_process GTest::gtest GTest::gtest_main)
target_compile_definitions(effects_user_test PRIVATE
  CRYSTALS_BIN="$<TARGET_FILE:crystals>"
  RESGEN_BIN="$<TARGET_FILE:resgen>"
  GLSLBAKE_BIN="$<TARGET_FILE:glslbake>"
  CRYSTALS_SHADERS="${CMAKE_SOURCE_DIR}/shaders"
  EFFECTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders"
  FUZZ_REGRESSIONS_DIR="${CMAKE_SOURCE_DIR}/tests/fuzz/regressions/effect")
add_dependencies(effects_user_test crystals resgen glslbake)
add_test(NAME effects_user_test COMMAND effects_user_test --gtest_brief=1)
set_tests_properties(effects_user_test PROPERTIES COST 35 LABELS render TIMEOUT 600 WORKING_DIRECTORY
                                                  ${CMAKE_CURRENT_BINARY_DIR})
