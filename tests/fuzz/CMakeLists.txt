# Fuzz targets, one per parser that reads what a user or an archive hands in. Each target's
# LLVMFuzzerTestOneInput is built twice:
# - always, as fuzz_replay_TARGET with replay_main.cpp: a ctest test (also under ASan) running
#   it once over corpus/TARGET (the seeds) and regressions/TARGET (inputs that once crashed it);
# - with CRYSTALS_FUZZ (preset `sanitize`, clang), as the libFuzzer program fuzz_TARGET, plus a
#   ctest test labelled `fuzz` running it for a few seconds. scripts/fuzz runs them longer.
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})

set(fuzz_targets res_archive reflect obj image effect options)
set(fuzz_libs_res_archive crystals_res)
set(fuzz_libs_reflect crystals_glsl)
set(fuzz_libs_obj crystals_scene)
set(fuzz_libs_image crystals_io)
set(fuzz_libs_effect crystals_glsl)
set(fuzz_libs_options crystals_cli)

# libFuzzer's coverage (-fsanitize=fuzzer-no-link) only in the libraries the targets fuzz: the
# rest of the sanitized tree (the renderer, its tests) links them too but needs no edge
# counters, and compiles faster without them. ASan's runtime has the coverage callbacks'
# defaults for the programs that are not fuzzers. Those libraries are built at -O1 (the last -O
# wins), for the fuzzers' speed; the rest of the tree at the preset's -O0, which compiles in half
# the time (the suite's budget).
if(CRYSTALS_FUZZ)
  foreach(lib crystals_res crystals_glsl crystals_scene crystals_io crystals_cli)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link -O1)
  endforeach()
endif()

# The seconds each target runs in the test suite: enough to exercise the build and the seeds.
set(CRYSTALS_FUZZ_TEST_SECONDS 3 CACHE STRING "Seconds each fuzz target runs in ctest (label fuzz)")

foreach(target IN LISTS fuzz_targets)
  set(inputs ${fuzz_dir}/corpus/${target})
  if(EXISTS ${fuzz_dir}/regressions/${target})
    list(APPEND inputs ${fuzz_dir}/regressions/${target})
  endif()
  foreach(kind replay fuzz)
    if(kind STREQUAL "fuzz" AND NOT CRYSTALS_FUZZ)
      continue()
    endif()
    set(exe fuzz_${kind}_${target})
    if(kind STREQUAL "fuzz")
      set(exe fuzz_${target})
    endif()
    add_executable(${exe} fuzz_${target}.cpp)
    target_link_libraries(${exe} PRIVATE crystals_options ${fuzz_libs_${target}})
    target_compile_definitions(${exe} PRIVATE
      CRYSTALS_FULLSCREEN_VERT="${PROJECT_SOURCE_DIR}/shaders/post/fullscreen.vert")
  endforeach()
  # Always: every seed and regression input once.
  target_sources(fuzz_replay_${target} PRIVATE replay_main.cpp)
  add_test(NAME fuzz_replay_${target} COMMAND fuzz_replay_${target} ${inputs})
  crystals_run_under_sanitizers(fuzz_replay_${target} TESTS fuzz_replay_${target})
  if(CRYSTALS_FUZZ)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_targets fuzz_${target})
    # New inputs go to the build folder's corpus (the first folder), never into the checkout.
    set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${target})
    file(MAKE_DIRECTORY ${work}/corpus ${work}/artifacts)
    add_test(NAME fuzz_${target}
             COMMAND fuzz_${target} -max_total_time=${CRYSTALS_FUZZ_TEST_SECONDS} -timeout=20
                     -rss_limit_mb=2560 -artifact_prefix=${work}/artifacts/ ${work}/corpus ${inputs})
    set_tests_properties(fuzz_${target} PROPERTIES LABELS fuzz)
  endif()
endforeach()

crystals_add_gtest(fuzz_regressions_test SOURCES regressions_test.cpp LIBS crystals_io ASAN)
target_compile_definitions(fuzz_regressions_test PRIVATE
                           CRYSTALS_FUZZ_REGRESSIONS="${fuzz_dir}/regressions")
