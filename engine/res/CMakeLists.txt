# The RES archive format: the reader (mapped, in-memory and table-only views), the writer, CRC-32C,
# and the checked POSIX file I/O they share. The engine's assets, the resgen tool and the tests
# link it.
crystals_add_layer(res
  SOURCES archive.cpp archive_file.cpp archive_table.cpp crc32c.cpp io.cpp mapped_file.cpp text.cpp writer.cpp
  PUBLIC_LIBS Threads::Threads)
