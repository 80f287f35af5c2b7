crystals_add_layer(core SOURCES errno_text.cpp interrupt_flag.cpp local_time.cpp log.cpp)
