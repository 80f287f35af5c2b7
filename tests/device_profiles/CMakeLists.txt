# The emulated devices: the layer (layer/), its own tests, and the suite under each profile.
add_subdirectory(layer)

# The layer's own tests: direct Vulkan calls through it on lavapipe (layer_test.profile).
# crystals_core: layer_fixture.hpp's NonMovable.
crystals_add_gtest(device_profiles_layer_test
                   SOURCES layer_test.cpp layer_memory_test.cpp layer_devices_test.cpp
                           layer_fixture.cpp
                   LIBS Vulkan::Vulkan crystals_core DEPENDS VkLayer_crystals_device_profile
                   LABELS render)
target_include_directories(device_profiles_layer_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set_tests_properties(device_profiles_layer_test PROPERTIES ENVIRONMENT
  "XDG_DATA_HOME=${device_profile_layer_home};CRYSTALS_DEVICE_PROFILE=${CMAKE_CURRENT_SOURCE_DIR}/layer_test.profile")

# The suite under each profile (profiles/*.profile): one ctest test per profile,
# device_profiles_NAME_test, each the same program with CRYSTALS_DEVICE_PROFILE set.
add_executable(device_profiles_suite profile_suite_test.cpp ../window/test_display.cpp)
target_link_libraries(device_profiles_suite PRIVATE crystals_options crystals_test_process
                                                    crystals_test_support GTest::gtest
                                                    GTest::gtest_main)
target_compile_definitions(device_profiles_suite PRIVATE
  CRYSTALS_BIN="$<TARGET_FILE:crystals>"
  CRYSTALS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/render/goldens"
  CRYSTALS_EFFECT_SHADERS="${PROJECT_SOURCE_DIR}/tests/effects/shaders"
  CRYSTALS_PROFILE_LAYER_HOME="${device_profile_layer_home}")
add_dependencies(device_profiles_suite crystals VkLayer_crystals_device_profile)
foreach(profile nvidia_rtx_4070 amd_rx_580_radv intel_arc_a380_anv apple_m1_moltenvk
                vulkan_1_1_minimum)
  add_test(NAME device_profiles_${profile}_test COMMAND device_profiles_suite --gtest_brief=1)
  set_tests_properties(device_profiles_${profile}_test PROPERTIES LABELS "render;window"
    TIMEOUT 300 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    ENVIRONMENT "CRYSTALS_DEVICE_PROFILE=${CMAKE_CURRENT_SOURCE_DIR}/profiles/${profile}.profile")
endforeach()

# device_profile_program(NAME SOURCE): a test program that runs crystals under profiles of its
# choosing (CRYSTALS_PROFILES), as ctest test NAME, label render.
function(device_profile_program name source)
  crystals_add_gtest(${name} SOURCES ${source} LIBS crystals_test_process crystals_test_support
                     RUNS crystals DEPENDS VkLayer_crystals_device_profile
                     DEFINITIONS CRYSTALS_PROFILES="${CMAKE_CURRENT_SOURCE_DIR}/profiles"
                                 CRYSTALS_PROFILE_LAYER_HOME="${device_profile_layer_home}"
                     LABELS render)
endfunction()

# The pipeline cache under two emulated devices with different pipelineCacheUUIDs.
device_profile_program(device_profiles_pipeline_cache_test pipeline_cache_test.cpp)
# More samplers than the emulated Vulkan 1.1 minimum allows (16 per stage): refused.
device_profile_program(device_profiles_sampler_limit_test sampler_limit_test.cpp)
