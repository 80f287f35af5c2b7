# The RES archive format: the reader (mapped, in-memory and table-only views), the writer, CRC-32C,
# the rule for entry names (entry_name),
# and the archive's streamed output (output_sink: copies with CRC-32C). Its files are the files
# layer's. The engine's assets, the resgen tool and the tests link it.
crystals_add_layer(res
  SOURCES archive.cpp archive_file.cpp archive_table.cpp checksummer.cpp crc32c.cpp entry_name.cpp
          mapped_file.cpp output_sink.cpp text.cpp writer.cpp
  LAYERS core files
  PUBLIC_LIBS Threads::Threads)
