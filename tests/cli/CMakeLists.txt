# Unit tests of the command-line layer (engine/cli): the options, their values, --script.
foreach(module options output_options scene_options text_values script_language uniform_option
               progress_option)
  crystals_add_gtest(cli_${module}_test SOURCES ${module}_test.cpp LIBS crystals_cli ASAN)
  target_include_directories(cli_${module}_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
endforeach()
