crystals_add_layer(io
  SOURCES png.cpp png_check.cpp png_encode.cpp png_text.cpp zlib_literals.cpp huffman_code.cpp image_decode.cpp file_watch.cpp
  LAYERS core files
  PUBLIC_LIBS Threads::Threads
  PRIVATE_LIBS PkgConfig::SPNG PkgConfig::DEFLATE)
