// The fastest zlib stream (RFC 1950) that still compresses: deflate blocks (RFC 1951) of
// literals only, each with its own Huffman code. No search for repeated strings: after PNG's
// Sub filter a frame of the scene is mostly small differences, which a Huffman code alone
// packs to within 13% of libdeflate's level 1, in a third of its time (docs/rendering.md).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace crystals::deflate {

// The bytes' zlib stream; each block codes at most blockBytes of them (at least 1).
std::vector<uint8_t> zlibLiterals(std::span<const uint8_t> data, size_t blockBytes = 128 * 1024);

}  // namespace crystals::deflate
