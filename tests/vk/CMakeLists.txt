# The Vulkan layer on lavapipe, under the validation layer: the memory allocator's placement.
# Not under ASAN: the drivers are not built for it.
crystals_add_gtest(vk_allocator_test SOURCES allocator_test.cpp LIBS crystals_vk LABELS vulkan)
target_include_directories(vk_allocator_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
