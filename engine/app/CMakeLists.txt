crystals_add_layer(app
  SOURCES
    benchmark_report.cpp
    camera_motion.cpp
    child_run.cpp
    compare_command.cpp
    compare_outputs.cpp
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
    self_check.cpp
    self_check_cases.cpp
    sequence_output.cpp
    simulation.cpp
    video_output.cpp
    window_app.cpp
    window_input.cpp
    window_controls.cpp
    window_output.cpp
    window_stats.cpp
  LAYERS core vk files res scene io compare assets render window cli
  PRIVATE_LIBS glfw)

# --self-check's references: the golden tests' cases and goldens (tests/render), and the
# references of the stages no other case draws (goldens/stages/), embedded as one RES archive.
set(reference_dir ${PROJECT_SOURCE_DIR}/tests/render)
file(STRINGS ${reference_dir}/golden_cases.txt case_lines REGEX "^[A-Za-z0-9_]+:")
set(reference_files golden_cases.txt)
foreach(line IN LISTS case_lines)
  string(REGEX REPLACE ":.*" "" case_name "${line}")
  list(APPEND reference_files goldens/${case_name}.png)
endforeach()
file(GLOB stage_files CONFIGURE_DEPENDS RELATIVE ${reference_dir} ${reference_dir}/goldens/stages/*.png)
list(APPEND reference_files ${stage_files})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${reference_dir}/golden_cases.txt)
resgen_add_archive(crystals_app NAME crystals_references BASE_DIR ${reference_dir}
  FILES ${reference_files})

# The version for --version and --benchmark's report.
set_source_files_properties(benchmark_report.cpp provenance.cpp PROPERTIES
  COMPILE_DEFINITIONS CRYSTALS_VERSION="${PROJECT_VERSION}")

add_executable(crystals main.cpp)
target_link_libraries(crystals PRIVATE crystals_app)
target_compile_definitions(crystals PRIVATE CRYSTALS_VERSION="${PROJECT_VERSION}")
# The program lands in build/PRESET/engine/, where the scripts and tests look for it.
set_target_properties(crystals PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/engine)
