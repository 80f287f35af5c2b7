# crystals_add_gtest(NAME SOURCES src... [LIBS lib...] [LABELS label...] [ASAN])
# One GoogleTest executable registered with ctest; ASAN also adds it to the asan_tests target
# and the "asan" label, so scripts/test runs it again under the sanitizers.
function(crystals_add_gtest name)
  cmake_parse_arguments(ARG "ASAN" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE crystals_options GTest::gtest GTest::gtest_main ${ARG_LIBS})
  set(labels ${ARG_LABELS})
  if(ARG_ASAN)
    list(APPEND labels asan)
    add_dependencies(asan_tests ${name})
  endif()
  add_test(NAME ${name} COMMAND ${name} --gtest_brief=1)
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" WORKING_DIRECTORY
                                          ${CMAKE_CURRENT_BINARY_DIR})
endfunction()
