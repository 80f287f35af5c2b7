# Helpers shared by the tests: PNG loading and image comparison for the golden-image tests, and
# child processes with time-outs (a time-out fails the running GoogleTest test) and their
# pseudo-terminals. Header-only: expect_contains, run_result, text_search, frame_names.
# Linked by name (target names are global), so the folders using them may come before this one.
add_library(crystals_test_support STATIC image_compare.cpp)
target_include_directories(crystals_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(crystals_test_support PUBLIC crystals_compare crystals_io PRIVATE crystals_options)

add_library(crystals_test_process STATIC process.cpp pseudo_terminal.cpp)
target_include_directories(crystals_test_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(crystals_test_process PUBLIC GTest::gtest PRIVATE crystals_options)

crystals_add_gtest(support_process_test SOURCES process_test.cpp LIBS crystals_test_process ASAN)
crystals_add_gtest(support_image_compare_test SOURCES image_compare_test.cpp
                   LIBS crystals_test_support ASAN)
target_compile_definitions(support_image_compare_test PRIVATE
                           CRYSTALS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/render/goldens")
