# VK_LAYER_CRYSTALS_device_profile: lavapipe presented as the device a profile describes, for the
# tests only (../README.md). An explicit layer: its manifest is generated into the build folder
# under xdg/vulkan/explicit_layer.d, which the tests reach with XDG_DATA_HOME, and it is enabled
# by name after the validation layer (VK_INSTANCE_LAYERS), so that it lies between validation
# and the driver and validation checks the program against the emulated device.
add_library(VkLayer_crystals_device_profile MODULE
            device_create.cpp format_queries.cpp image_calls.cpp layer_entry.cpp layer_state.cpp
            memory_calls.cpp physical_queries.cpp pipeline_calls.cpp profile_fields.cpp
            profile_parse.cpp surface_queries.cpp)
target_link_libraries(VkLayer_crystals_device_profile PRIVATE crystals_options Vulkan::Headers)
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
