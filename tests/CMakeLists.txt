# One folder per module under test; each adds its own executables.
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
