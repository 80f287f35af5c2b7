// PNG encoding into memory, chosen by measurement for frame sequences (1280x720 frames of the
// scene, one core; figures in docs/rendering.md and docs/performance.md): every row with the
// Sub filter, deflated as Huffman-coded literals with one code for the picture
// (io/zlib_literals), and RGB when every pixel is opaque. Faster than libdeflate's level 1 by
// more than twice for some 15% more bytes, ten times as fast as stb_image_write.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace crystals {

// rgba: width * height * 4 bytes, rows top to bottom unless `bottomUp`. Returns the PNG file's
// bytes, or throws crystals::Error (a size of 0 or over 65535, a buffer of the wrong size).
// Thread-safe: each call uses its own compressor.
std::vector<uint8_t> encodePng(uint32_t width, uint32_t height, std::span<const uint8_t> rgba,
                               bool bottomUp);
// The same into `png` (its bytes replaced, its capacity kept): a caller that encodes frame
// after frame into one vector spares each frame a fresh megabyte of pages.
void encodePng(uint32_t width, uint32_t height, std::span<const uint8_t> rgba, bool bottomUp,
               std::vector<uint8_t>& png);

// The same in two halves, for a caller that filters the rows in one place and deflates them in
// another (a sequence filters each frame as it takes it from the read-back buffer, in place
// of a copy, and its encoder threads deflate): the rows as PNG filters them (each one's filter
// byte first; RGB when every pixel is opaque) into `filtered`, its bytes replaced, its capacity
// kept; then the PNG of those rows, the same bytes as encodePng's.
void filterPngRows(uint32_t width, uint32_t height, std::span<const uint8_t> rgba, bool bottomUp,
                   std::vector<uint8_t>& filtered);
void encodeFilteredPng(uint32_t width, uint32_t height, std::span<const uint8_t> filtered,
                       std::vector<uint8_t>& png);

}  // namespace crystals
