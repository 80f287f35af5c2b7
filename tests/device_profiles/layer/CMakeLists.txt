# VK_LAYER_CRYSTALS_device_profile: lavapipe presented as the device a profile describes, for the
# tests only (../README.md). An explicit layer: its manifest is generated into the build folder
# under xdg/vulkan/explicit_layer.d, which the tests reach with XDG_DATA_HOME. A program loads it
# through VK_LAYER_CRYSTALS_device_profile_stack, an implicit meta layer that
# CRYSTALS_DEVICE_PROFILE_STACK=1 enables: the validation layer, then this one, so that it lies
# between validation and the driver and validation checks the program against the emulated
# device. (Not VK_INSTANCE_LAYERS: the loader then warns through the debug messenger, which
# --validate counts.)
add_library(VkLayer_crystals_device_profile MODULE
            device_create.cpp format_queries.cpp image_calls.cpp layer_entry.cpp layer_state.cpp
            memory_calls.cpp physical_queries.cpp pipeline_calls.cpp profile_fields.cpp queue_calls.cpp
            profile_parse.cpp surface_queries.cpp cache_calls.cpp)
target_link_libraries(VkLayer_crystals_device_profile PRIVATE crystals_options Vulkan::Headers)
# support/layer_chain.hpp: the loader chain both test layers walk.
target_include_directories(VkLayer_crystals_device_profile PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set(device_profile_layer_home ${CMAKE_CURRENT_BINARY_DIR}/xdg PARENT_SCOPE)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/xdg/vulkan/explicit_layer.d/VkLayer_crystals_device_profile.json CONTENT [[
{
    "file_format_version": "1.1.2",
    "layer": {
        "name": "VK_LAYER_CRYSTALS_device_profile",
        "type": "GLOBAL",
        "library_path": "$<TARGET_FILE:VkLayer_crystals_device_profile>",
        "api_version": "1.3.0",
        "implementation_version": "1",
        "description": "crystals tests: lavapipe presented as the device CRYSTALS_DEVICE_PROFILE describes"
    }
}
]])
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/xdg/vulkan/implicit_layer.d/VkLayer_crystals_device_profile_stack.json CONTENT [[
{
    "file_format_version": "1.1.2",
    "layer": {
        "name": "VK_LAYER_CRYSTALS_device_profile_stack",
        "type": "GLOBAL",
        "api_version": "1.3.0",
        "implementation_version": "1",
        "description": "crystals tests: the validation layer above VK_LAYER_CRYSTALS_device_profile",
        "component_layers": ["VK_LAYER_KHRONOS_validation", "VK_LAYER_CRYSTALS_device_profile"],
        "enable_environment": { "CRYSTALS_DEVICE_PROFILE_STACK": "1" },
        "disable_environment": { "CRYSTALS_DEVICE_PROFILE_STACK_OFF": "1" }
    }
}
]])
