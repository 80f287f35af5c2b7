# Unit tests of the command-line layer (engine/cli): the options, their values, --script.
foreach(module options text_values script_language uniform_option progress_option)
  crystals_add_gtest(cli_${module}_test SOURCES ${module}_test.cpp LIBS crystals_cli ASAN)
endforeach()
