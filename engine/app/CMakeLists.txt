crystals_add_layer(app
  SOURCES
    benchmark_report.cpp
    camera_motion.cpp
    compare_command.cpp
    event_playback.cpp
    existing_frames.cpp
    encoder_process.cpp
    encoder_queue.cpp
    frame_output.cpp
    frame_stats.cpp
    glfw_callbacks.cpp
    headless.cpp
    interrupt.cpp
    overlay.cpp
    overlay_data.cpp
    overlay_uniforms.cpp
    overlay_font.cpp
    overlay_panel.cpp
    overlay_plot.cpp
    overlay_text_runs.cpp
    pipeline_cache_file.cpp
    presentation_choice.cpp
    progress.cpp
    progress_line.cpp
    provenance.cpp
    render_setup.cpp
    resident_pages.cpp
    screenshot.cpp
    script_playback.cpp
    sequence_output.cpp
    simulation.cpp
    video_output.cpp
    window_app.cpp
    window_input.cpp
    window_controls.cpp
    window_output.cpp
    window_stats.cpp
  LAYERS core vk files scene io compare assets render window cli
  PRIVATE_LIBS glfw)

# The version for --version and --benchmark's report.
set_source_files_properties(benchmark_report.cpp provenance.cpp PROPERTIES
  COMPILE_DEFINITIONS CRYSTALS_VERSION="${PROJECT_VERSION}")

add_executable(crystals main.cpp)
target_link_libraries(crystals PRIVATE crystals_app)
target_compile_definitions(crystals PRIVATE CRYSTALS_VERSION="${PROJECT_VERSION}")
# The program lands in build/PRESET/engine/, where the scripts and tests look for it.
set_target_properties(crystals PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/engine)
