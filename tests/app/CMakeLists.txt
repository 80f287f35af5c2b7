# The crystals program on the command line: bad inputs, exit codes, outputs.
crystals_add_gtest(app_cli_test
                   SOURCES cli_test.cpp cli_assets_test.cpp cli_output_test.cpp cli_benchmark_test.cpp
                           cli_devices_test.cpp contract_test.cpp
                   LIBS crystals_test_process crystals_test_support ZLIB::ZLIB ${CMAKE_DL_LIBS}
                   RUNS crystals resgen LABELS app COST 17)

# Frame sequences: PNG patterns, --first-frame pieces under GNU parallel, videos through ffmpeg
# (Debian packages parallel and ffmpeg), real signals; outputs that cannot be completed (a full
# disk through sh's ulimit -f, an ffmpeg that stops reading), outputs that block (FIFOs, pipes)
# until a real signal ends the run.
# resume_test counts vkQueueSubmit with the fault layer (tests/fault_layer).
crystals_add_gtest(app_sequence_test
                   SOURCES sequence_test.cpp sequence_video_test.cpp sequence_signals_test.cpp
                           video_test.cpp progress_log_test.cpp resume_test.cpp
                           blocking_output_test.cpp
                   LIBS crystals_test_process crystals_test_support
                   RUNS crystals DEPENDS VkLayer_crystals_fault
                   DEFINITIONS CRYSTALS_FAULT_LAYER_HOME="${PROJECT_BINARY_DIR}/tests/fault_layer/xdg"
                   LABELS app COST 40 TIMEOUT 600)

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
crystals_add_gtest(app_pipeline_cache_test
                   SOURCES pipeline_cache_test.cpp pipeline_cache_links_test.cpp
                   LIBS crystals_test_process crystals_test_support RUNS crystals LABELS app COST 14)

# The start-up pages given back (no sanitizer: it reads this process's own page map).
crystals_add_gtest(app_resident_pages_test SOURCES resident_pages_test.cpp LIBS crystals_app)

# crystals --compare on real renders and the goldens, its report in Chromium
# (report_browser_test), --self-check with the references built in and altered ones.
crystals_add_gtest(app_compare_test
                   SOURCES compare_test.cpp report_browser_test.cpp self_check_test.cpp
                   LIBS crystals_test_process crystals_test_support RUNS crystals
                   DEFINITIONS CRYSTALS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/render/goldens"
                   LABELS app COST 25)
