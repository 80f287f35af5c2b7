# Render farms: docs/rendering.md's Slurm job array, read from the document, submitted to a
# one-node Slurm that the test starts as root (munged, slurmctld, slurmd: slurm_cluster.hpp).
# Skipped, with the reason, where that cannot start. Release tree only:
# it checks the document's job, whose program the other tests sanitize.
add_executable(farm_slurm_test slurm_test.cpp slurm_cluster.cpp)
target_link_libraries(farm_slurm_test PRIVATE crystals_options crystals_doc_examples
                                              crystals_test_process GTest::gtest GTest::gtest_main)
target_compile_definitions(farm_slurm_test PRIVATE CRYSTALS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                   CRYSTALS_BIN="$<TARGET_FILE:crystals>")
add_dependencies(farm_slurm_test crystals)
add_test(NAME farm_slurm_test COMMAND farm_slurm_test --gtest_brief=1)
set_tests_properties(farm_slurm_test PROPERTIES COST 14 LABELS farm TIMEOUT 300
                                                SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
                                                WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
