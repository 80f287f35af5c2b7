# The crystals program on the command line: bad inputs, exit codes, outputs.
add_executable(app_cli_test cli_test.cpp cli_assets_test.cpp cli_output_test.cpp cli_benchmark_test.cpp
                            cli_devices_test.cpp contract_test.cpp)
target_link_libraries(app_cli_test PRIVATE crystals_options crystals_test_process
                                           crystals_test_support ZLIB::ZLIB GTest::gtest
                                           GTest::gtest_main ${CMAKE_DL_LIBS})
target_compile_definitions(app_cli_test PRIVATE CRYSTALS_BIN="$<TARGET_FILE:crystals>"
                                                RESGEN_BIN="$<TARGET_FILE:resgen>")
add_dependencies(app_cli_test crystals resgen)
add_test(NAME app_cli_test COMMAND app_cli_test --gtest_brief=1)
set_tests_properties(app_cli_test PROPERTIES COST 17 LABELS app WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# Frame sequences: PNG patterns, --first-frame pieces under GNU parallel, videos through ffmpeg
# (Debian packages parallel and ffmpeg), real signals; outputs that cannot be completed (a full
# disk through sh's ulimit -f, an ffmpeg that stops reading), outputs that block (FIFOs, pipes)
# until a real signal ends the run.
add_executable(app_sequence_test sequence_test.cpp sequence_video_test.cpp sequence_signals_test.cpp
                                 video_test.cpp progress_log_test.cpp resume_test.cpp
                                 blocking_output_test.cpp)
target_link_libraries(app_sequence_test PRIVATE crystals_options crystals_test_process
                                                crystals_test_support GTest::gtest GTest::gtest_main)
# resume_test counts vkQueueSubmit with the fault layer (tests/fault_layer).
target_compile_definitions(app_sequence_test PRIVATE CRYSTALS_BIN="$<TARGET_FILE:crystals>"
  CRYSTALS_FAULT_LAYER_HOME="${PROJECT_BINARY_DIR}/tests/fault_layer/xdg")
add_dependencies(app_sequence_test crystals VkLayer_crystals_fault)
add_test(NAME app_sequence_test COMMAND app_sequence_test --gtest_brief=1)
set_tests_properties(app_sequence_test PROPERTIES COST 40 LABELS app TIMEOUT 600 WORKING_DIRECTORY
                                                  ${CMAKE_CURRENT_BINARY_DIR})

crystals_add_gtest(app_encoder_queue_test SOURCES encoder_queue_test.cpp LIBS crystals_app ASAN)
crystals_add_gtest(app_encoder_queue_prepare_test SOURCES encoder_queue_prepare_test.cpp LIBS crystals_app ASAN)
# --out as PNG on real files: one destination resolved once, a pattern's files each in turn.
crystals_add_gtest(app_frame_output_test SOURCES frame_output_test.cpp LIBS crystals_app
                   crystals_test_support ASAN)

# The app's modules without a GPU: the overlay's data and text runs, frame statistics, the scene
# over time, --events.
foreach(module overlay_data overlay_text_runs overlay_plot frame_stats simulation event_playback overlay_uniforms
        progress_line)
  crystals_add_gtest(app_${module}_test SOURCES ${module}_test.cpp LIBS crystals_app ASAN)
endforeach()

# The pipeline cache between runs, real files in the test's folder (docs/portability.md).
add_executable(app_pipeline_cache_test pipeline_cache_test.cpp pipeline_cache_links_test.cpp)
target_link_libraries(app_pipeline_cache_test PRIVATE crystals_options crystals_test_process
                                                      crystals_test_support GTest::gtest
                                                      GTest::gtest_main)
target_compile_definitions(app_pipeline_cache_test PRIVATE CRYSTALS_BIN="$<TARGET_FILE:crystals>")
add_dependencies(app_pipeline_cache_test crystals)
add_test(NAME app_pipeline_cache_test COMMAND app_pipeline_cache_test --gtest_brief=1)
set_tests_properties(app_pipeline_cache_test PROPERTIES COST 14 LABELS app WORKING_DIRECTORY
                                                        ${CMAKE_CURRENT_BINARY_DIR})

# The start-up pages given back (no sanitizer: it reads this process's own page map).
crystals_add_gtest(app_resident_pages_test SOURCES resident_pages_test.cpp LIBS crystals_app)

# crystals --compare on real renders and the goldens, its report in Chromium
# (report_browser_test), --self-check with the references built in and altered ones.
add_executable(app_compare_test compare_test.cpp report_browser_test.cpp self_check_test.cpp)
target_link_libraries(app_compare_test PRIVATE crystals_options crystals_test_process
                                               crystals_test_support GTest::gtest GTest::gtest_main)
target_compile_definitions(app_compare_test PRIVATE CRYSTALS_BIN="$<TARGET_FILE:crystals>"
  CRYSTALS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/render/goldens")
add_dependencies(app_compare_test crystals)
add_test(NAME app_compare_test COMMAND app_compare_test --gtest_brief=1)
set_tests_properties(app_compare_test PROPERTIES COST 25 LABELS app WORKING_DIRECTORY
                                                 ${CMAKE_CURRENT_BINARY_DIR})
