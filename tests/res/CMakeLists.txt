# Tests of the RES library (engine/res): CRC-32C, the reader, the writer. Their support (files,
# archives written by hand, running a built tool) is shared with the resgen tool's tests.
add_library(res_test_support STATIC support.cpp)
target_link_libraries(res_test_support PUBLIC crystals_options crystals_test_process)
target_include_directories(res_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}  # support.hpp, golden.hpp
                                                   ${PROJECT_SOURCE_DIR}/tests)  # support/

foreach(module crc32c reader malformed_archive writer checksums)
  crystals_add_gtest(res_${module}_test SOURCES ${module}_test.cpp LIBS crystals_res res_test_support ASAN)
endforeach()
