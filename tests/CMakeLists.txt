# One folder per module under test; each adds its own executables.

# The tests' own code is built without optimisation in the release preset too: it builds a
# quarter faster (two thirds of the release build is test code), and what the tests measure is
# the optimised program and libraries they run.
add_compile_options($<$<CONFIG:Release>:-O0>)
# The longest tests carry a COST in their folders (their seconds on 2 cores, roughly): ctest
# starts them first, so that none is left running alone at the end of the suite. A fresh build
# tree has no timings of its own for ctest to order them by.
file(GLOB test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS test_dirs)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The tests' XDG_CACHE_HOME: a folder under the build tree's temporary area, so that no test
# reads or writes the user's ~/.cache: crystals' pipeline cache (crystals/), the validation
# layer's shader_validation_cache, Mesa's shader cache (mesa_shader_cache/: what lavapipe
# compiled, shared by the tests as it was in ~/.cache). Set in ctest's own environment by a
# script it reads before any test runs, so every test inherits it, gtest_discover_tests' ones
# and those of a plain `ctest` included; a test that needs a cache of its own (tests/app's
# pipeline_cache_test) sets its own.
set(crystals_test_cache_home ${CMAKE_BINARY_DIR}/Testing/Temporary/xdg-cache)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/xdg_cache_home.cmake
     "set(ENV{XDG_CACHE_HOME} [==[${crystals_test_cache_home}]==])\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_BINARY_DIR}/xdg_cache_home.cmake)

# One precompiled GoogleTest header for every test program and test library: parsing gtest.h
# was two thirds of each test file's compile (1.5 of 2.3 s, 141 files in each preset).
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp CONTENT "")
add_library(crystals_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp)
target_link_libraries(crystals_test_pch PRIVATE crystals_options GTest::gtest)
target_precompile_headers(crystals_test_pch PRIVATE <gtest/gtest.h>)

# crystals_reuse_test_pch(DIR): every C++ target under DIR that links GoogleTest reuses it.
function(crystals_reuse_test_pch dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(target STREQUAL "crystals_test_pch" OR type STREQUAL "INTERFACE_LIBRARY" OR
       type STREQUAL "UTILITY")
      continue()
    endif()
    get_target_property(libs ${target} LINK_LIBRARIES)
    if(libs MATCHES "GTest::")
      target_precompile_headers(${target} REUSE_FROM crystals_test_pch)
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    crystals_reuse_test_pch(${subdir})
  endforeach()
endfunction()
crystals_reuse_test_pch(${CMAKE_CURRENT_SOURCE_DIR})
