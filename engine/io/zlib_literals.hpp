// The fastest zlib stream (RFC 1950) that still compresses: deflate blocks (RFC 1951) of
// literals only, each with its own Huffman code. No search for repeated strings: after PNG's
// Sub filter a frame of the scene is mostly small differences, which a Huffman code alone
// packs to within 13% of libdeflate's level 1, in a tenth of its time (docs/rendering.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace crystals::deflate {

// A zlib stream written block by block into memory the caller sized with bound(): a caller
// that makes its data in pieces (PNG rows) codes each piece while it is still in the cache.
class ZlibWriter {
  public:
    // The most bytes a stream of `bytes` takes in `blocks` blocks (at least 1).
    static size_t bound(size_t bytes, size_t blocks);
    // Writes the stream's header at `out`.
    explicit ZlibWriter(uint8_t* out);
    // One block coding `data` (may be empty) with a Huffman code of its own; the last one
    // ends the deflate stream.
    void block(std::span<const uint8_t> data, bool last);
    // After the last block: the Adler-32 of every byte. Returns the end of the stream.
    uint8_t* finish();

  private:
    uint8_t* out_;
    uint64_t acc_ = 0;    // bits not yet stored, lowest first
    unsigned count_ = 0;  // how many
    uint32_t adler_ = 1;
};

// The bytes' zlib stream; each block codes at most blockBytes of them (at least 1).
std::vector<uint8_t> zlibLiterals(std::span<const uint8_t> data, size_t blockBytes = 128 * 1024);

}  // namespace crystals::deflate
