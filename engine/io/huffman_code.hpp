// Length-limited Huffman codes in the form deflate stores them (RFC 1951, 3.2.2): a code length
// per symbol, and the canonical codes those lengths define.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace crystals::deflate {

// A code length per symbol (0: unused), none above maxBits, from how often each symbol occurs.
// The code is always complete: when fewer than two symbols occur, the first unused ones get a
// length of 1, so that every decoder accepts it. counts.size() must not exceed 2^maxBits.
std::vector<uint8_t> huffmanLengths(std::span<const uint32_t> counts, unsigned maxBits);

// The canonical code of each symbol for those lengths, its bits reversed: deflate sends a code's
// first bit first, into the lowest free bit of the stream.
std::vector<uint16_t> canonicalCodes(std::span<const uint8_t> lengths);

}  // namespace crystals::deflate
