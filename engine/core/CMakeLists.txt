crystals_add_layer(core SOURCES interrupt_flag.cpp local_time.cpp log.cpp)
