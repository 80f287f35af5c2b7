# Unit tests of the core layer (engine/core).
crystals_add_gtest(core_log_test SOURCES log_test.cpp LIBS crystals_core ASAN)
