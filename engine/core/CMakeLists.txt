crystals_add_layer(core SOURCES local_time.cpp log.cpp)
