# Render tests on lavapipe: golden images of the real program under validation, and the maths
# of the GL-to-Vulkan conventions.
include(GoogleTest)

add_executable(render_golden_test golden_test.cpp msaa_test.cpp sky_cache_frames_test.cpp
                                  host_sky_frames_test.cpp golden_cases.cpp headless_run.cpp)
target_link_libraries(render_golden_test PRIVATE crystals_options crystals_test_support
                                                 crystals_test_process GTest::gtest GTest::gtest_main)
target_compile_definitions(render_golden_test PRIVATE
  CRYSTALS_BIN="$<TARGET_FILE:crystals>"
  CRYSTALS_GOLDEN_CASES="${CMAKE_CURRENT_SOURCE_DIR}/golden_cases.txt"
  CRYSTALS_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/goldens"
  CRYSTALS_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
add_dependencies(render_golden_test crystals)
gtest_discover_tests(render_golden_test DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 120
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
crystals_run_under_sanitizers(render_golden_test DISCOVERED render)

# The renderer's pure parts, without a GPU: the GL-to-Vulkan projection, the overlay's moves,
# removals and additions of effects, the effects' uniforms, the sky cache's choice per frame.
crystals_add_gtest(render_unit_test
                   SOURCES projection_test.cpp chain_edit_test.cpp effect_uniforms_test.cpp
                           sky_cache_test.cpp host_sky_test.cpp
                   LIBS crystals_render ASAN)

crystals_add_gtest(render_effects_test SOURCES effects_test.cpp headless_run.cpp
                   LIBS crystals_test_support crystals_test_process RUNS crystals LABELS render ASAN)

# A long headless run's resident memory, sampled from /proc while it runs.
crystals_add_gtest(render_memory_test SOURCES constant_memory_test.cpp
                   LIBS crystals_test_support crystals_test_process RUNS crystals
                   LABELS render COST 20 TIMEOUT 300)

# The frames in flight on lavapipe, under the validation layer (engine/render/frame_ring).
# Not under ASAN: the drivers are not built for it.
crystals_add_gtest(render_frame_ring_test SOURCES frame_ring_test.cpp LIBS crystals_render
                   LABELS vulkan)
target_include_directories(render_frame_ring_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/

# The frames' colour images on lavapipe, under the validation layer (engine/render/targets): one
# set per frame slot, read in place by the host. Not under ASAN, as above.
crystals_add_gtest(render_frame_images_test SOURCES frame_images_test.cpp LIBS crystals_render
                   LABELS vulkan)
target_include_directories(render_frame_images_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
