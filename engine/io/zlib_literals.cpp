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
// Deflate's limit. Three codes and the 7 bits left over from the last store fit one 64-bit
// word, so that the coding loop stores once per three bytes. (A limit of 12 bits, for four
// codes a store, was no faster and 3% larger: a frame's blocks have many rare differences.)
constexpr unsigned kMaxCodeBits = 15;
constexpr size_t kCodesPerStore = 3;
constexpr unsigned kMaxLengthCodeBits = 7;
// The order in which a dynamic block sends the code lengths of its code-length code.
constexpr std::array<uint8_t, 19> kLengthCodeOrder = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                      11, 4,  12, 3, 13, 2, 14, 1, 15};
// Large blocks count one run of bytes in kSampleEvery (literalLengths).
constexpr size_t kSampleRun = 4096, kSampleEvery = 4;
// A block's header and end of block: 17 + 19 * 3 + 259 * 7 + 12 bits, under 256 bytes.
constexpr size_t kBlockOverhead = 256;
// The stream's header and Adler-32, and the 8 bytes every store writes past the last bit.
constexpr size_t kStreamOverhead = 2 + 4 + 8;

static_assert(7 + kCodesPerStore * kMaxCodeBits <= 64,
              "the codes and the bits left over fill one store");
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

// Each byte's code and its length, as one word (code | length << 16): one load a byte.
using CodeTable = std::array<uint32_t, kLiteralCodes>;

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

// Four histograms, summed, so that consecutive equal bytes do not wait on each other.
void countBytes(std::span<const uint8_t> data, std::array<uint32_t, kLiteralCodes>& counts) {
    std::array<std::array<uint32_t, 256>, 4> partial{};
    size_t i = 0;
    for (; i + 4 <= data.size(); i += 4)
        for (int lane = 0; lane < 4; ++lane) ++partial[lane][data[i + lane]];
    for (; i < data.size(); ++i) ++partial[0][data[i]];
    for (unsigned s = 0; s < 256; ++s)
        counts[s] += partial[0][s] + partial[1][s] + partial[2][s] + partial[3][s];
}

// The literal code of `data`, from how often each byte occurs in it. Counting is half the
// coding's time, so a large block counts one run of kSampleRun bytes in kSampleEvery (the
// same runs every time: the stream depends only on the data); every byte value then gets a
// code, the ones not seen the longest, which costs a frame 0.3% of its size.
std::vector<uint8_t> literalLengths(std::span<const uint8_t> data) {
    std::array<uint32_t, kLiteralCodes> counts{};
    if (data.size() < kSampleRun * kSampleEvery * 4) {
        countBytes(data, counts);
    } else {
        for (size_t at = 0; at < data.size(); at += kSampleRun * kSampleEvery)
            countBytes(data.subspan(at, std::min(kSampleRun, data.size() - at)), counts);
        for (unsigned s = 0; s < 256; ++s) counts[s] = counts[s] * kSampleEvery + 1;
    }
    counts[kEndOfBlock] = 1;
    return huffmanLengths(counts, kMaxCodeBits);
}

// The literals, then the end of block. Each group of kCodesPerStore codes is joined first,
// apart from the stream's bit count (groups do not wait on each other), then put with one
// shift, one store: the dependent chain is two steps a group instead of two a byte.
void putLiterals(Bits& bits, std::span<const uint8_t> data, const CodeTable& table) {
    uint8_t* out = bits.out;
    uint64_t acc = bits.acc;
    unsigned count = bits.count;
    const uint8_t* d = data.data();
    size_t k = 0;
    for (; k + kCodesPerStore <= data.size(); k += kCodesPerStore) {
        uint64_t group = 0;
        unsigned groupBits = 0;
        for (size_t j = 0; j < kCodesPerStore; ++j) {
            const uint32_t e = table[d[k + j]];
            group |= uint64_t{e & 0xffffu} << groupBits;
            groupBits += e >> 16;
        }
        acc |= group << count;
        count += groupBits;
        std::memcpy(out, &acc, 8);
        out += count >> 3;
        acc >>= count & ~7u;
        count &= 7;
    }
    bits = {out, acc, count};
    for (; k < data.size(); ++k) bits.put(table[d[k]] & 0xffffu, table[d[k]] >> 16);
    bits.put(table[kEndOfBlock] & 0xffffu, table[kEndOfBlock] >> 16);
}

}  // namespace

size_t ZlibWriter::bound(size_t bytes, size_t blocks) {
    return bytes * kMaxCodeBits / 8 + 1 + std::max<size_t>(blocks, 1) * kBlockOverhead +
           kStreamOverhead;
}

ZlibWriter::ZlibWriter(uint8_t* out) : out_(out + 2) {
    out[0] = 0x78;  // CMF: deflate, a 32 KiB window
    out[1] = 0x01;  // FLG: (CMF * 256 + FLG) % 31 == 0, no dictionary
}

void ZlibWriter::block(std::span<const uint8_t> data, bool last) {
    const std::vector<uint8_t> lengths = literalLengths(data);
    const std::vector<uint16_t> codes = canonicalCodes(lengths);
    CodeTable table{};
    for (unsigned s = 0; s < kLiteralCodes; ++s) table[s] = codes[s] | uint32_t{lengths[s]} << 16;
    Bits bits{out_, acc_, count_};
    putHeader(bits, lengths, last);
    putLiterals(bits, data, table);
    out_ = bits.out;
    acc_ = bits.acc;
    count_ = bits.count;
    adler_ = libdeflate_adler32(adler_, data.data(), data.size());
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
