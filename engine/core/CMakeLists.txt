crystals_add_layer(core SOURCES command_line.cpp errno_text.cpp interrupt_flag.cpp local_time.cpp log.cpp)
