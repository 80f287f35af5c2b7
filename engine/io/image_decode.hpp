// PNG decoding to RGBA8 (libspng, checking chunk CRCs and the zlib Adler-32), from bytes in
// memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace crystals {

struct DecodedImage {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;  // rows top to bottom, as stored in the file
};

// Throws crystals::Error naming `label` when the bytes are not a well-formed PNG.
DecodedImage decodeImage(std::span<const std::byte> bytes, const std::string& label);

struct ImageSize {
    uint32_t width = 0, height = 0;
};
// The dimensions in the PNG's header, read without decoding (to check a pixel budget first).
// Throws crystals::Error naming `label` when the header is not a well-formed PNG one.
ImageSize readImageSize(std::span<const std::byte> bytes, const std::string& label);

}  // namespace crystals
