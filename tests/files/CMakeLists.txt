# The files layer: the one output policy (new paths, regular files, links, FIFOs, devices,
# descriptors, "-"), failed and uncommitted outputs, regular-file reads, the frames' names.
foreach(t output output_special read temporary_sweep)
  crystals_add_gtest(files_${t}_test SOURCES ${t}_test.cpp support.cpp LIBS crystals_files ASAN)
  target_include_directories(files_${t}_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
endforeach()
crystals_add_gtest(files_frame_pattern_test SOURCES frame_pattern_test.cpp LIBS crystals_files ASAN)
