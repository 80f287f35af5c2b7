// Text chunks (PNG's tEXt: a keyword, a NUL, a Latin-1 value) in the PNGs crystals writes: what
// drew each picture (docs/compare.md#provenance), added apart from the encoder (io/png_encode)
// and read back by `crystals --compare`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace crystals {

struct PngTextField {
    std::string key;    // 1..79 printable ASCII characters
    std::string value;  // printable ASCII; any other byte is written as '?'
    bool operator==(const PngTextField&) const = default;
};

// Inserts one tEXt chunk per field, in order, before the IEND chunk that ends `png` (an
// encoder's output). Throws crystals::Error for a key PNG does not allow, or when `png` does
// not end with IEND.
void addTextChunks(std::vector<uint8_t>& png, std::span<const PngTextField> fields);

// The tEXt chunks of a PNG file's bytes, in file order; reading stops at the first chunk that
// does not fit the file (the pixels are not decoded, CRCs not checked: for display only).
std::vector<PngTextField> readTextChunks(std::span<const std::byte> bytes);

}  // namespace crystals
