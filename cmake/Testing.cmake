# crystals_add_gtest(NAME SOURCES src... [LIBS lib...] [LABELS label...] [RUNS program...]
#                    [DEPENDS target...] [DEFINITIONS def...] [COST n] [TIMEOUT s]
#                    [PROPERTIES prop value...] [ASAN])
# One GoogleTest executable registered with ctest, run in its build folder. RUNS: programs of
# the build that the test runs, each built first and named to it as <PROGRAM>_BIN (crystals:
# CRYSTALS_BIN="$<TARGET_FILE:crystals>"); DEPENDS: other targets built first (a layer);
# DEFINITIONS: its other compile definitions; COST, TIMEOUT, PROPERTIES: its ctest properties.
# ASAN also runs it under the sanitizers (crystals_run_under_sanitizers).
function(crystals_add_gtest name)
  cmake_parse_arguments(ARG "ASAN" "COST;TIMEOUT"
                        "SOURCES;LIBS;LABELS;RUNS;DEPENDS;DEFINITIONS;PROPERTIES" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "crystals_add_gtest(${name}): unexpected arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE crystals_options GTest::gtest GTest::gtest_main ${ARG_LIBS})
  foreach(program IN LISTS ARG_RUNS)
    string(TOUPPER ${program} upper)
    target_compile_definitions(${name} PRIVATE ${upper}_BIN="$<TARGET_FILE:${program}>")
  endforeach()
  if(ARG_DEFINITIONS)
    target_compile_definitions(${name} PRIVATE ${ARG_DEFINITIONS})
  endif()
  if(ARG_RUNS OR ARG_DEPENDS)
    add_dependencies(${name} ${ARG_RUNS} ${ARG_DEPENDS})
  endif()
  add_test(NAME ${name} COMMAND ${name} --gtest_brief=1)
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" WORKING_DIRECTORY
                                          ${CMAKE_CURRENT_BINARY_DIR} ${ARG_PROPERTIES})
  if(DEFINED ARG_COST)
    set_tests_properties(${name} PROPERTIES COST ${ARG_COST})
  endif()
  if(DEFINED ARG_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT})
  endif()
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
