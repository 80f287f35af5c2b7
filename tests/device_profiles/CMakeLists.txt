# The emulated devices: the layer (layer/), its own tests, and the suite under each profile.
add_subdirectory(layer)

# The layer's own tests: direct Vulkan calls through it on lavapipe (layer_test.profile).
add_executable(device_profiles_layer_test layer_test.cpp layer_fixture.cpp)
target_link_libraries(device_profiles_layer_test PRIVATE crystals_options Vulkan::Vulkan
                                                         GTest::gtest GTest::gtest_main)
add_dependencies(device_profiles_layer_test VkLayer_crystals_device_profile)
add_test(NAME device_profiles_layer_test COMMAND device_profiles_layer_test --gtest_brief=1)
set_tests_properties(device_profiles_layer_test PROPERTIES LABELS "render" ENVIRONMENT
  "XDG_DATA_HOME=${device_profile_layer_home};CRYSTALS_DEVICE_PROFILE=${CMAKE_CURRENT_SOURCE_DIR}/layer_test.profile")
