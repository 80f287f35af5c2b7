#include "io/zlib_literals.hpp"

#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <memory>

#include "io/huffman_code.hpp"

namespace crystals::deflate {
namespace {

constexpr unsigned kEndOfBlock = 256;
constexpr unsigned kLiteralCodes = 257;  // the 256 bytes and the end of block
constexpr unsigned kMaxCodeBits = 15;
constexpr unsigned kMaxLengthCodeBits = 7;
// The order in which a dynamic block sends the code lengths of its code-length code.
constexpr std::array<uint8_t, 19> kLengthCodeOrder = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                      11, 4,  12, 3, 13, 2, 14, 1, 15};

static_assert(std::endian::native == std::endian::little,
              "BitWriter stores 32-bit words as deflate's little-endian bytes");

// Bits into bytes, lowest bit first, as deflate packs them, into a buffer sized beforehand.
class BitWriter {
  public:
    explicit BitWriter(uint8_t* out) : out_(out) {}
    // value < 2^bits, bits <= 16.
    void put(uint32_t value, unsigned bits) {
        acc_ |= uint64_t{value} << count_;
        count_ += bits;
        drain();
    }
    // Two codes of at most 15 bits, one check for a full word.
    void put2(uint32_t v0, unsigned b0, uint32_t v1, unsigned b1) {
        acc_ |= uint64_t{v0} << count_;
        count_ += b0;
        acc_ |= uint64_t{v1} << count_;
        count_ += b1;
        drain();
    }
    void drain() {
        if (count_ >= 32) {
            const uint32_t word = uint32_t(acc_);
            std::memcpy(out_, &word, 4);
            out_ += 4;
            acc_ >>= 32;
            count_ -= 32;
        }
    }
    // The last partial bytes, zero-padded; returns the end of what was written.
    uint8_t* flush() {
        for (; count_ > 0; count_ = count_ > 8 ? count_ - 8 : 0) {
            *out_++ = uint8_t(acc_);
            acc_ >>= 8;
        }
        return out_;
    }

  private:
    uint8_t* out_;
    uint64_t acc_ = 0;
    unsigned count_ = 0;
};

// One dynamic block (BTYPE 2): its header, the literals, the end of block.
void putBlock(BitWriter& bits, std::span<const uint8_t> data, bool last) {
    // Four histograms, summed, so that consecutive equal bytes do not wait on each other.
    std::array<std::array<uint32_t, kLiteralCodes>, 4> partial{};
    size_t i = 0;
    for (; i + 4 <= data.size(); i += 4)
        for (int lane = 0; lane < 4; ++lane) ++partial[lane][data[i + lane]];
    for (; i < data.size(); ++i) ++partial[0][data[i]];
    std::array<uint32_t, kLiteralCodes> counts{};
    for (unsigned s = 0; s < kLiteralCodes; ++s)
        counts[s] = partial[0][s] + partial[1][s] + partial[2][s] + partial[3][s];
    counts[kEndOfBlock] = 1;
    const std::vector<uint8_t> lengths = huffmanLengths(counts, kMaxCodeBits);
    const std::vector<uint16_t> codes = canonicalCodes(lengths);

    // The code lengths of the 257 literal codes and of two distance codes (never used; two
    // of length 1 make a complete code that every inflater accepts), sent as themselves
    // (code-length symbols 0-15) with their own Huffman code.
    std::array<uint8_t, kLiteralCodes + 2> allLengths{};
    std::copy(lengths.begin(), lengths.end(), allLengths.begin());
    allLengths[kLiteralCodes] = allLengths[kLiteralCodes + 1] = 1;
    std::array<uint32_t, 19> lengthCounts{};
    for (uint8_t len : allLengths) ++lengthCounts[len];
    const std::vector<uint8_t> lengthLengths = huffmanLengths(lengthCounts, kMaxLengthCodeBits);
    const std::vector<uint16_t> lengthCodes = canonicalCodes(lengthLengths);
    unsigned sent = 19;
    while (sent > 4 && lengthLengths[kLengthCodeOrder[sent - 1]] == 0) --sent;

    bits.put(last ? 1 : 0, 1);
    bits.put(2, 2);                    // BTYPE: dynamic Huffman codes
    bits.put(kLiteralCodes - 257, 5);  // HLIT
    bits.put(2 - 1, 5);                // HDIST
    bits.put(sent - 4, 4);             // HCLEN
    for (unsigned k = 0; k < sent; ++k) bits.put(lengthLengths[kLengthCodeOrder[k]], 3);
    for (uint8_t len : allLengths) bits.put(lengthCodes[len], lengthLengths[len]);

    size_t k = 0;
    for (; k + 2 <= data.size(); k += 2) {
        const uint8_t a = data[k], b = data[k + 1];
        bits.put2(codes[a], lengths[a], codes[b], lengths[b]);
    }
    for (; k < data.size(); ++k) bits.put(codes[data[k]], lengths[data[k]]);
    bits.put(codes[kEndOfBlock], lengths[kEndOfBlock]);
}

}  // namespace

std::vector<uint8_t> zlibLiterals(std::span<const uint8_t> data, size_t blockBytes) {
    blockBytes = std::max<size_t>(blockBytes, 1);
    // Worst case: 15 bits a byte; a block's header and end under 256 bytes (17 + 19 * 3 +
    // 259 * 7 + 15 bits); the stream's header and check. Left uninitialised: zeroing it would
    // cost a tenth of the time.
    const size_t bound = data.size() * 15 / 8 + (data.size() / blockBytes + 1) * 256 + 16;
    const std::unique_ptr<uint8_t[]> out(new uint8_t[bound]);
    out[0] = 0x78;  // CMF: deflate, a 32 KiB window
    out[1] = 0x01;  // FLG: (CMF * 256 + FLG) % 31 == 0, no dictionary
    BitWriter bits(out.get() + 2);
    size_t at = 0;
    do {
        const size_t n = std::min(blockBytes, data.size() - at);
        putBlock(bits, data.subspan(at, n), at + n == data.size());
        at += n;
    } while (at < data.size());
    uint8_t* end = bits.flush();
    const uint32_t adler = libdeflate_adler32(1, data.data(), data.size());
    for (int shift = 24; shift >= 0; shift -= 8) *end++ = uint8_t(adler >> shift);
    return std::vector<uint8_t>(out.get(), end);
}

}  // namespace crystals::deflate
