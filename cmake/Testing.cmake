# crystals_add_gtest(NAME SOURCES src... [LIBS lib...] [LABELS label...] [ASAN])
# One GoogleTest executable registered with ctest; ASAN also runs it under the sanitizers
# (crystals_run_under_sanitizers).
function(crystals_add_gtest name)
  cmake_parse_arguments(ARG "ASAN" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE crystals_options GTest::gtest GTest::gtest_main ${ARG_LIBS})
  add_test(NAME ${name} COMMAND ${name} --gtest_brief=1)
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" WORKING_DIRECTORY
                                          ${CMAKE_CURRENT_BINARY_DIR})
  if(ARG_ASAN)
    crystals_run_under_sanitizers(${name} TESTS ${name})
  endif()
endfunction()

# The environment of every test under the sanitizers (docs/sanitizers.md): the preload that
# keeps the driver and the layers mapped until LeakSanitizer reports (tests/sanitizers), the
# suppressions of their own leaks (tests/sanitizers/lsan.supp), UBSan's stack on a report.
set(CRYSTALS_KEEP_LOADED_DIR ${CMAKE_BINARY_DIR}/tests/sanitizers)
set(CRYSTALS_SANITIZER_ENVIRONMENT)
if(CRYSTALS_SANITIZE OR CRYSTALS_FUZZ)
  set(CRYSTALS_SANITIZER_ENVIRONMENT
      "LD_PRELOAD=${CRYSTALS_KEEP_LOADED_DIR}/libcrystals_keep_loaded.so"
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp:print_suppressions=0"
      "UBSAN_OPTIONS=print_stacktrace=1")
endif()

# crystals_run_under_sanitizers(TARGET [TESTS test...] [DISCOVERED label...])
# Adds TARGET to asan_tests (scripts/test builds it in the preset `sanitize`) and labels its
# tests asan, with the sanitizer environment. DISCOVERED: the tests come from
# gtest_discover_tests(TARGET), named only when ctest runs; they get the labels given and asan.
function(crystals_run_under_sanitizers target)
  cmake_parse_arguments(ARG "" "" "TESTS;DISCOVERED" ${ARGN})
  add_dependencies(asan_tests ${target})
  if(DEFINED ARG_DISCOVERED)
    # gtest_discover_tests' PROPERTIES cannot hold a list (LABELS "render;asan"): this script,
    # included after its own, sets them on the tests it listed in ${target}_TESTS.
    set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_sanitizers.cmake)
    set(labels ${ARG_DISCOVERED} asan)
    file(WRITE ${script}
         "if(DEFINED ${target}_TESTS)\n"
         "  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS [==[${labels}]==]\n"
         "                       ENVIRONMENT [==[${CRYSTALS_SANITIZER_ENVIRONMENT}]==])\n"
         "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
  endif()
  foreach(test IN LISTS ARG_TESTS)
    set_property(TEST ${test} APPEND PROPERTY LABELS asan)
    if(CRYSTALS_SANITIZER_ENVIRONMENT)
      set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT ${CRYSTALS_SANITIZER_ENVIRONMENT})
    endif()
  endforeach()
endfunction()
