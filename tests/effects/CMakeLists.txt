# User effects (--effect), hot reload, baked effects (resgen bake): the real crystals binary on
# lavapipe under validation, checked against CPU references of a --effects none render.
crystals_add_gtest(effects_user_test
                   SOURCES user_effects_test.cpp hot_reload_test.cpp slow_compile_reload_test.cpp
                           program_checks_test.cpp
                           effect_limits_test.cpp asset_limits_test.cpp vertex_stage_test.cpp
                           uniform_option_test.cpp
                           effects_support.cpp
                           ${CMAKE_SOURCE_DIR}/tests/render/headless_run.cpp
                   LIBS crystals_test_support crystals_test_process
                   RUNS crystals resgen glslbake
                   DEFINITIONS CRYSTALS_SHADERS="${CMAKE_SOURCE_DIR}/shaders"
                               EFFECTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders"
                               FUZZ_REGRESSIONS_DIR="${CMAKE_SOURCE_DIR}/tests/fuzz/regressions/effect"
                   LABELS render COST 35 TIMEOUT 600)
target_include_directories(effects_user_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/render)
