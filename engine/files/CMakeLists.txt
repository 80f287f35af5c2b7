# POSIX files for both programs: checked descriptors, regular-file reads with a size limit, the
# names of our own descriptors ("-", /dev/stdout, /dev/fd/N), the one output module that decides
# how a destination path is written (docs/architecture.md#file-outputs), and the names of the
# frames a run writes (frame_pattern).
crystals_add_layer(files
  SOURCES error.cpp descriptor.cpp read.cpp descriptor_name.cpp replacement.cpp destination.cpp
          output.cpp temporary_sweep.cpp frame_pattern.cpp
  LAYERS core)
