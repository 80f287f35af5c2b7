# VK_LAYER_CRYSTALS_fault (fault_layer.cpp): a Vulkan layer, for the tests only, that makes one
# chosen call fail with VK_ERROR_DEVICE_LOST or VK_ERROR_OUT_OF_DEVICE_MEMORY. Its manifest is
# generated into the build folder as an implicit layer that only CRYSTALS_FAULT_LAYER=1 enables;
# fault_test points the loader at it with XDG_DATA_HOME (nothing is installed, nothing outside
# the tests sees it). Not VK_ADD_LAYER_PATH with VK_INSTANCE_LAYERS or VK_LOADER_LAYERS_ENABLE:
# the loader then sends a warning through the debug messenger, which --validate counts.
add_library(VkLayer_crystals_fault MODULE fault_layer.cpp)
target_link_libraries(VkLayer_crystals_fault PRIVATE crystals_options Vulkan::Headers)
# support/layer_chain.hpp: the loader chain both test layers walk.
target_include_directories(VkLayer_crystals_fault PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set(fault_layer_home ${CMAKE_CURRENT_BINARY_DIR}/xdg)
file(GENERATE OUTPUT ${fault_layer_home}/vulkan/implicit_layer.d/VkLayer_crystals_fault.json CONTENT [[
{
    "file_format_version": "1.1.2",
    "layer": {
        "name": "VK_LAYER_CRYSTALS_fault",
        "type": "GLOBAL",
        "library_path": "$<TARGET_FILE:VkLayer_crystals_fault>",
        "api_version": "1.3.0",
        "implementation_version": "1",
        "description": "crystals tests: makes CRYSTALS_FAULT_CALL fail after CRYSTALS_FAULT_AFTER calls",
        "enable_environment": { "CRYSTALS_FAULT_LAYER": "1" },
        "disable_environment": { "CRYSTALS_FAULT_LAYER_OFF": "1" }
    }
}
]])

crystals_add_gtest(fault_test SOURCES fault_test.cpp ../window/test_display.cpp
                   LIBS crystals_test_process crystals_test_support
                   RUNS crystals DEPENDS VkLayer_crystals_fault
                   DEFINITIONS CRYSTALS_FAULT_LAYER_HOME="${fault_layer_home}"
                   LABELS render window)
