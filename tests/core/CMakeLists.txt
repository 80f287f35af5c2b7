# Unit tests of the core layer (engine/core).
crystals_add_gtest(core_log_test SOURCES log_test.cpp LIBS crystals_core ASAN)
crystals_add_gtest(core_command_line_test SOURCES command_line_test.cpp LIBS crystals_core ASAN)
crystals_add_gtest(core_non_copyable_test SOURCES non_copyable_test.cpp LIBS crystals_core ASAN)
crystals_add_gtest(core_band_workers_test SOURCES band_workers_test.cpp LIBS crystals_core ASAN)
