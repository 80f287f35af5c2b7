crystals_add_layer(core SOURCES log.cpp)
