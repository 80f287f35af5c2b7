// The fastest zlib stream (RFC 1950) that still compresses: deflate blocks (RFC 1951) of
// literals only, each with a Huffman code of its own or the caller's. No search for repeated
// strings: after PNG's Sub filter a frame of the scene is mostly small differences, which a Huffman
// code alone packs to within 13% of libdeflate's level 1, in a tenth of its time
// (docs/rendering.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace crystals::deflate {

// A literal code (the 256 byte values and the end of block) with its coding tables: made once
// for a whole picture from the counts of a sample of its bytes, or by ZlibWriter::block for
// each block.
class LiteralCode {
  public:
    // counts: how often each byte value occurs (in a sample); a value counted 0 gets no code
    // and must not be coded. Without `pairs` (a small block, where making the table of pairs
    // would cost more than it saves) the bytes are coded one by one.
    explicit LiteralCode(std::span<const uint32_t, 256> counts, bool pairs = true);
    const std::vector<uint8_t>& lengths() const { return lengths_; }
    // Two bytes' codes as one, by first | second << 8: the joined code | its length << 32.
    const uint64_t* pairs() const { return pairs_.empty() ? nullptr : pairs_.data(); }
    uint32_t single(unsigned symbol) const { return singles_[symbol]; }

  private:
    std::vector<uint8_t> lengths_;  // 257: the bytes and the end of block
    std::vector<uint32_t> singles_;
    std::vector<uint64_t> pairs_;
};

// Counts of byte values, added to `counts`.
void countBytes(std::span<const uint8_t> data, std::span<uint32_t, 256> counts);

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
    // The same in pieces, with a code the caller made: begin() sends the code, literals()
    // codes any number of bytes with it, end() closes the block.
    void begin(const LiteralCode& code, bool last);
    void literals(std::span<const uint8_t> data);
    void end();
    // After the last block: the Adler-32 of every byte. Returns the end of the stream.
    uint8_t* finish();

  private:
    uint8_t* out_;
    uint64_t acc_ = 0;    // bits not yet stored, lowest first
    unsigned count_ = 0;  // how many
    uint32_t adler_ = 1;
    const LiteralCode* code_ = nullptr;  // of the open block
};

// The bytes' zlib stream; each block codes at most blockBytes of them (at least 1).
std::vector<uint8_t> zlibLiterals(std::span<const uint8_t> data, size_t blockBytes = 128 * 1024);

}  // namespace crystals::deflate
