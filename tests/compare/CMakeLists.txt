# Unit tests of the compare layer (engine/compare) without a GPU: heat maps, the pairs of two
# folders (real files in the test's folder), each pair's outcome and the report's files.
crystals_add_gtest(compare_heat_map_test SOURCES heat_map_test.cpp LIBS crystals_compare ASAN)
crystals_add_gtest(compare_pairs_test SOURCES pairs_test.cpp LIBS crystals_compare ASAN)
target_include_directories(compare_pairs_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # temp_dir.hpp
crystals_add_gtest(compare_report_test SOURCES report_test.cpp LIBS crystals_compare ASAN)
target_include_directories(compare_report_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
