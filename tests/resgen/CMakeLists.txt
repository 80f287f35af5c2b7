# Tests of the resgen tool and resgen_add_archive; their support is tests/res's.
# The commands on a source tree (source_tree.hpp): packing and reading, what is refused, usage,
# verify, atomic output.
foreach(t cli inputs usage verify atomic_output)
  crystals_add_gtest(resgen_${t}_test SOURCES ${t}_test.cpp LIBS crystals_res res_test_support ASAN)
  target_compile_definitions(resgen_${t}_test PRIVATE RESGEN_EXE="$<TARGET_FILE:resgen>"
                                                      RESREAD_EXE="$<TARGET_FILE_DIR:resgen>/resread")
  add_dependencies(resgen_${t}_test resgen)
endforeach()

# Special -o destinations (FIFOs, devices, descriptors, links); unpack into a prepared folder.
foreach(t output unpack)
  crystals_add_gtest(resgen_${t}_test SOURCES ${t}_test.cpp LIBS crystals_res res_test_support ASAN)
  target_compile_definitions(resgen_${t}_test PRIVATE RESGEN_EXE="$<TARGET_FILE:resgen>")
  add_dependencies(resgen_${t}_test resgen)
endforeach()

# An archive of the files under data/, embedded into the test executable.
crystals_add_gtest(resgen_embed_test SOURCES embed_test.cpp LIBS crystals_res res_test_support ASAN)
resgen_add_archive(resgen_embed_test NAME resgen_test_data BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data
                   FILES hello.txt empty.txt sub/numbers.txt)
target_compile_definitions(resgen_embed_test PRIVATE
                           RESGEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The same mistakes worded alike by every resgen command and glslbake (one option table each).
crystals_add_gtest(resgen_option_words_test SOURCES option_words_test.cpp LIBS crystals_res
                   res_test_support ASAN)
target_compile_definitions(resgen_option_words_test PRIVATE RESGEN_EXE="$<TARGET_FILE:resgen>"
                                                            GLSLBAKE_EXE="$<TARGET_FILE:glslbake>")
add_dependencies(resgen_option_words_test resgen glslbake)
