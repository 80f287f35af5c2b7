# Unit tests of the io layer (engine/io): PNG writing and decoding, our deflate, the file watch,
# the one row flip.
crystals_add_gtest(io_png_test SOURCES png_test.cpp LIBS crystals_io stb ASAN)
target_include_directories(io_png_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/temp_dir.hpp
crystals_add_gtest(io_image_decode_test SOURCES image_decode_test.cpp LIBS crystals_io ASAN)
crystals_add_gtest(io_image_rows_test SOURCES image_rows_test.cpp LIBS crystals_io ASAN)
crystals_add_gtest(io_deflate_test SOURCES deflate_test.cpp LIBS crystals_io ZLIB::ZLIB ASAN)  # zlib inflates what we deflate
# The encoder in two halves (a sequence's filter on push, deflate on its threads) against one call.
crystals_add_gtest(io_png_filtered_test SOURCES png_filtered_test.cpp LIBS crystals_io ASAN)
# The poller of hot reload, without a GPU.
crystals_add_gtest(io_file_watch_test SOURCES file_watch_test.cpp LIBS crystals_io)
# --skip-existing's check of a frame on disk, against the encoder's output and libspng.
crystals_add_gtest(io_png_check_test SOURCES png_check_test.cpp LIBS crystals_io PkgConfig::DEFLATE ASAN)
# A frame-sized PNG as stb_image, libpng and the ffmpeg program read it; the same bytes on any
# thread after any other picture.
find_package(PNG REQUIRED)
crystals_add_gtest(io_png_readers_test SOURCES png_readers_test.cpp
                   LIBS crystals_io crystals_test_process stb PNG::PNG)
target_include_directories(io_png_readers_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The text chunks of what drew a picture (io/png_text), through the encoder and libspng.
crystals_add_gtest(io_png_text_test SOURCES png_text_test.cpp LIBS crystals_io ASAN)
