# Helpers shared by the tests: PNG loading and image comparison for the golden-image tests.
# Linked by name (target names are global), so the folders using it may come before this one.
add_library(crystals_test_support STATIC image_compare.cpp)
target_include_directories(crystals_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(crystals_test_support PUBLIC crystals_io PRIVATE crystals_options stb)
