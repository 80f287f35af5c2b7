crystals_add_layer(core SOURCES band_workers.cpp command_line.cpp errno_text.cpp interrupt_flag.cpp local_time.cpp log.cpp
  PUBLIC_LIBS Threads::Threads)
