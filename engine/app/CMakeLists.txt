crystals_add_layer(app
  SOURCES
    shared/benchmark_report.cpp shared/event_playback.cpp shared/frame_stats.cpp
    shared/interrupt.cpp shared/pipeline_cache_file.cpp shared/provenance.cpp
    shared/render_setup.cpp shared/resident_pages.cpp shared/simulation.cpp
    headless/encoder_process.cpp headless/encoder_queue.cpp headless/existing_frames.cpp
    headless/frame_output.cpp headless/headless.cpp headless/progress.cpp headless/progress_line.cpp
    headless/sequence_output.cpp headless/video_output.cpp
    window/screenshot.cpp window/window_app.cpp window/window_controls.cpp window/window_stats.cpp
    input/camera_motion.cpp input/glfw_callbacks.cpp input/input.cpp input/script_playback.cpp
    input/window_input.cpp
    overlay/overlay.cpp overlay/overlay_data.cpp overlay/overlay_font.cpp overlay/overlay_panel.cpp
    overlay/overlay_plot.cpp overlay/overlay_text_runs.cpp overlay/overlay_uniforms.cpp
    checks/child_run.cpp checks/compare_command.cpp checks/compare_outputs.cpp checks/self_check.cpp
    checks/self_check_cases.cpp
  LAYERS core vk files res glsl scene io compare assets render window cli present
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
set_source_files_properties(shared/benchmark_report.cpp shared/provenance.cpp PROPERTIES
  COMPILE_DEFINITIONS CRYSTALS_VERSION="${PROJECT_VERSION}")

add_executable(crystals main.cpp)
target_link_libraries(crystals PRIVATE crystals_app)
target_compile_definitions(crystals PRIVATE CRYSTALS_VERSION="${PROJECT_VERSION}")
# The program lands in build/PRESET/engine/, where the scripts and tests look for it.
set_target_properties(crystals PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/engine)
