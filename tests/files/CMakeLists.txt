# The files layer: the one output policy (new paths, regular files, links, FIFOs, devices,
# descriptors, "-"), failed and uncommitted outputs, regular-file reads.
foreach(t output output_special read temporary_sweep)
  crystals_add_gtest(files_${t}_test SOURCES ${t}_test.cpp support.cpp LIBS crystals_files ASAN)
  target_include_directories(files_${t}_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
endforeach()
