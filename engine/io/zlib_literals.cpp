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
// Under deflate's limit of 15: two bytes are coded with one lookup of their joined code
// (LiteralCode::pairs), and two such pairs and the 7 bits left over from the last store fit one
// 64-bit word, so that the coding loop looks up twice and stores once per four bytes, where
// it looked up three times a store before. The table of 65,536 pairs is 512 KiB, mostly in the
// cache: a frame's differences are few values. 14 bits cost a frame 1.5% of its size against
// 15, 13 bits 3.5% (a frame has many rare differences).
constexpr unsigned kMaxCodeBits = 14;
constexpr unsigned kPairLengthShift = 32;
constexpr uint64_t kPairCodeMask = (uint64_t{1} << kPairLengthShift) - 1;
constexpr unsigned kMaxLengthCodeBits = 7;
// The order in which a dynamic block sends the code lengths of its code-length code.
constexpr std::array<uint8_t, 19> kLengthCodeOrder = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                      11, 4,  12, 3, 13, 2, 14, 1, 15};
// Large blocks count one run of bytes in kSampleEvery (literalCounts).
constexpr size_t kSampleRun = 4096, kSampleEvery = 4;
// A block's header and end of block: 17 + 19 * 3 + 259 * 7 + 12 bits, under 256 bytes.
constexpr size_t kBlockOverhead = 256;
// The stream's header and Adler-32, and the 8 bytes every store writes past the last bit.
constexpr size_t kStreamOverhead = 2 + 4 + 8;

static_assert(7 + 4 * kMaxCodeBits <= 64, "two pairs and the bits left over fill one store");
static_assert(2 * kMaxCodeBits < kPairLengthShift, "a pair's code stays below its length");
static_assert(std::endian::native == std::endian::little,
              "Bits stores 64-bit words as deflate's little-endian bytes");

// Bits into bytes, lowest bit first, as deflate packs them. Whole bytes are stored after each
// put, as one 8-byte store (the buffer has room, ZlibWriter::bound), so fewer than 8 bits wait.
// A local copy of the writer's state: kept in registers, where stores through a byte pointer
// would otherwise make the compiler reload members after each one.
struct Bits {
    uint8_t* out;
    uint64_t acc;
    unsigned count;

    // value < 2^bits, bits <= 16.
    void put(uint32_t value, unsigned bits) {
        acc |= uint64_t{value} << count;
        count += bits;
        store();
    }
    void store() {
        std::memcpy(out, &acc, 8);
        out += count >> 3;
        acc >>= count & ~7u;
        count &= 7;
    }
};

// The block's header: its type and the code lengths of its literal code, themselves coded.
void putHeader(Bits& bits, const std::vector<uint8_t>& lengths, bool last) {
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
}

// The counts of `data`'s bytes. Counting is half the coding's time, so a large block counts
// one run of kSampleRun bytes in kSampleEvery (the same runs every time: the stream depends
// only on the data); every byte value then gets a code, the ones not seen the longest, which
// costs a frame 0.3% of its size.
std::array<uint32_t, 256> literalCounts(std::span<const uint8_t> data) {
    std::array<uint32_t, 256> counts{};
    if (data.size() < kSampleRun * kSampleEvery * 4) {
        countBytes(data, counts);
    } else {
        for (size_t at = 0; at < data.size(); at += kSampleRun * kSampleEvery)
            countBytes(data.subspan(at, std::min(kSampleRun, data.size() - at)), counts);
        for (uint32_t& c : counts) c = c * kSampleEvery + 1;
    }
    return counts;
}

// The literals. Each group of four bytes is joined first from two pair lookups, apart from the
// stream's bit count (groups do not wait on each other), then put with one shift, one store.
void putLiterals(Bits& bits, std::span<const uint8_t> data, const LiteralCode& code) {
    uint8_t* out = bits.out;
    uint64_t acc = bits.acc;
    unsigned count = bits.count;
    const uint64_t* pairs = code.pairs();
    const uint8_t* d = data.data();
    size_t k = 0;
    for (; pairs && k + 4 <= data.size(); k += 4) {
        uint32_t four;
        std::memcpy(&four, d + k, 4);
        const uint64_t first = pairs[four & 0xffffu], second = pairs[four >> 16];
        const unsigned firstBits = first >> kPairLengthShift;
        const uint64_t group = (first & kPairCodeMask) | (second & kPairCodeMask) << firstBits;
        acc |= group << count;
        count += firstBits + (second >> kPairLengthShift);
        std::memcpy(out, &acc, 8);
        out += count >> 3;
        acc >>= count & ~7u;
        count &= 7;
    }
    bits = {out, acc, count};
    for (; k < data.size(); ++k) {
        const uint32_t e = code.single(d[k]);
        bits.put(e & 0xffffu, e >> 16);
    }
}

}  // namespace

LiteralCode::LiteralCode(std::span<const uint32_t, 256> counts, bool pairs) {
    std::array<uint32_t, kLiteralCodes> all{};
    std::copy(counts.begin(), counts.end(), all.begin());
    all[kEndOfBlock] = 1;
    lengths_ = huffmanLengths(all, kMaxCodeBits);
    const std::vector<uint16_t> codes = canonicalCodes(lengths_);
    singles_.resize(kLiteralCodes);
    for (unsigned s = 0; s < kLiteralCodes; ++s)
        singles_[s] = codes[s] | uint32_t{lengths_[s]} << 16;
    if (!pairs) return;
    pairs_.resize(256 * 256);
    for (unsigned second = 0; second < 256; ++second)
        for (unsigned first = 0; first < 256; ++first)
            pairs_[first | second << 8] =
                (codes[first] | uint64_t{codes[second]} << lengths_[first]) |
                uint64_t(lengths_[first] + lengths_[second]) << kPairLengthShift;
}

// Four histograms, summed, so that consecutive equal bytes do not wait on each other.
void countBytes(std::span<const uint8_t> data, std::span<uint32_t, 256> counts) {
    std::array<std::array<uint32_t, 256>, 4> partial{};
    size_t i = 0;
    for (; i + 4 <= data.size(); i += 4)
        for (int lane = 0; lane < 4; ++lane) ++partial[lane][data[i + lane]];
    for (; i < data.size(); ++i) ++partial[0][data[i]];
    for (unsigned s = 0; s < 256; ++s)
        counts[s] += partial[0][s] + partial[1][s] + partial[2][s] + partial[3][s];
}

size_t ZlibWriter::bound(size_t bytes, size_t blocks) {
    return bytes * kMaxCodeBits / 8 + 1 + std::max<size_t>(blocks, 1) * kBlockOverhead +
           kStreamOverhead;
}

ZlibWriter::ZlibWriter(uint8_t* out) : out_(out + 2) {
    out[0] = 0x78;  // CMF: deflate, a 32 KiB window
    out[1] = 0x01;  // FLG: (CMF * 256 + FLG) % 31 == 0, no dictionary
}

void ZlibWriter::block(std::span<const uint8_t> data, bool last) {
    // The table of pairs costs about as much as coding 40,000 bytes.
    const LiteralCode code(literalCounts(data), data.size() >= 64 * 1024);
    begin(code, last);
    literals(data);
    end();
}

void ZlibWriter::begin(const LiteralCode& code, bool last) {
    code_ = &code;
    Bits bits{out_, acc_, count_};
    putHeader(bits, code.lengths(), last);
    out_ = bits.out;
    acc_ = bits.acc;
    count_ = bits.count;
}

void ZlibWriter::literals(std::span<const uint8_t> data) {
    Bits bits{out_, acc_, count_};
    putLiterals(bits, data, *code_);
    out_ = bits.out;
    acc_ = bits.acc;
    count_ = bits.count;
    adler_ = libdeflate_adler32(adler_, data.data(), data.size());
}

void ZlibWriter::end() {
    Bits bits{out_, acc_, count_};
    const uint32_t e = code_->single(kEndOfBlock);
    bits.put(e & 0xffffu, e >> 16);
    out_ = bits.out;
    acc_ = bits.acc;
    count_ = bits.count;
    code_ = nullptr;
}

uint8_t* ZlibWriter::finish() {
    // The last partial byte, zero-padded (the bits above count_ are zero).
    if (count_ > 0) *out_++ = uint8_t(acc_);
    acc_ = 0;
    count_ = 0;
    for (int shift = 24; shift >= 0; shift -= 8) *out_++ = uint8_t(adler_ >> shift);
    return out_;
}

std::vector<uint8_t> zlibLiterals(std::span<const uint8_t> data, size_t blockBytes) {
    blockBytes = std::max<size_t>(blockBytes, 1);
    const size_t blocks = std::max<size_t>(1, (data.size() + blockBytes - 1) / blockBytes);
    // Left uninitialised: zeroing it would cost a tenth of the time.
    const std::unique_ptr<uint8_t[]> out(new uint8_t[ZlibWriter::bound(data.size(), blocks)]);
    ZlibWriter writer(out.get());
    size_t at = 0;
    do {
        const size_t n = std::min(blockBytes, data.size() - at);
        writer.block(data.subspan(at, n), at + n == data.size());
        at += n;
    } while (at < data.size());
    return std::vector<uint8_t>(out.get(), writer.finish());
}

}  // namespace crystals::deflate
