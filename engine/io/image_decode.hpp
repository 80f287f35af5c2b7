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
// The same decode into `out` (no buffer of its own: a cube face goes straight into its
// staging memory), which must hold exactly width * height * 4 bytes; returns the size. Throws
// crystals::Error naming `label` when the bytes are not a well-formed PNG or do not fill `out`.
ImageSize decodeImageInto(std::span<const std::byte> bytes, const std::string& label,
                          std::span<uint8_t> out);
// The dimensions in the PNG's header, read without decoding (to check a pixel budget first).
// Throws crystals::Error naming `label` when the header is not a well-formed PNG one.
ImageSize readImageSize(std::span<const std::byte> bytes, const std::string& label);

}  // namespace crystals
