// The PNG encoder's own deflate: Huffman codes (limits, completeness, canonical order) and its
// zlib streams, read back by zlib itself, an independent inflater.
#include <gtest/gtest.h>
#include <zlib.h>

#include <array>
#include <numeric>
#include <random>

#include "io/huffman_code.hpp"
#include "io/zlib_literals.hpp"

namespace crystals::deflate {
namespace {

// Kraft's sum in units of 2^-maxBits: exactly 2^maxBits for a complete prefix code.
uint64_t kraftSum(const std::vector<uint8_t>& lengths, unsigned maxBits) {
    uint64_t sum = 0;
    for (uint8_t len : lengths)
        if (len > 0) sum += uint64_t{1} << (maxBits - len);
    return sum;
}

std::vector<uint8_t> inflated(const std::vector<uint8_t>& stream, size_t expectedSize) {
    std::vector<uint8_t> out(expectedSize + 1);
    uLongf size = out.size();
    EXPECT_EQ(uncompress(out.data(), &size, stream.data(), stream.size()), Z_OK);
    out.resize(size);
    return out;
}

TEST(HuffmanLengths, FrequentSymbolsGetShorterCodes) {
    const std::vector<uint32_t> counts = {100, 1, 50, 0, 25};
    const std::vector<uint8_t> lengths = huffmanLengths(counts, 15);
    EXPECT_EQ(lengths[3], 0);
    EXPECT_LE(lengths[0], lengths[2]);
    EXPECT_LE(lengths[2], lengths[4]);
    EXPECT_LE(lengths[4], lengths[1]);
    EXPECT_EQ(kraftSum(lengths, 15), uint64_t{1} << 15);
}

TEST(HuffmanLengths, FibonacciCountsAreLimitedAndStayComplete) {
    // Fibonacci counts make the deepest unlimited Huffman tree: 29 symbols, depth 28.
    std::vector<uint32_t> counts = {1, 1};
    while (counts.size() < 29)
        counts.push_back(counts[counts.size() - 1] + counts[counts.size() - 2]);
    for (unsigned maxBits : {7u, 15u}) {
        const std::vector<uint8_t> lengths = huffmanLengths(counts, maxBits);
        for (uint8_t len : lengths) {
            EXPECT_GE(len, 1);
            EXPECT_LE(len, maxBits);
        }
        EXPECT_EQ(kraftSum(lengths, maxBits), uint64_t{1} << maxBits) << maxBits;
    }
}

TEST(HuffmanLengths, OneOrNoSymbolStillMakesACompleteCode) {
    EXPECT_EQ(huffmanLengths(std::vector<uint32_t>{0, 0, 7, 0}, 15),
              (std::vector<uint8_t>{1, 0, 1, 0}));
    EXPECT_EQ(huffmanLengths(std::vector<uint32_t>{0, 0, 0}, 15), (std::vector<uint8_t>{1, 1, 0}));
}

TEST(CanonicalCodes, FollowTheExampleOfRfc1951) {
    // RFC 1951 3.2.2: lengths (3, 3, 3, 3, 3, 2, 4, 4) give 010 011 100 101 110 00 1110 1111,
    // here bit-reversed.
    const std::vector<uint8_t> lengths = {3, 3, 3, 3, 3, 2, 4, 4};
    const std::vector<uint16_t> expected = {0b010, 0b110, 0b001,  0b101,
                                            0b011, 0b00,  0b0111, 0b1111};
    EXPECT_EQ(canonicalCodes(lengths), expected);
}

TEST(ZlibLiterals, ZlibReadsBackEveryKindOfInput) {
    std::mt19937 random(7);
    std::vector<std::vector<uint8_t>> inputs = {{}, {42}, std::vector<uint8_t>(100000, 0)};
    std::vector<uint8_t> noise(300000);
    for (uint8_t& b : noise) b = uint8_t(random());
    inputs.push_back(noise);
    std::vector<uint8_t> skewed(300000);  // a geometric distribution: codes up to the limit
    std::geometric_distribution<int> geometric(0.5);
    for (uint8_t& b : skewed) b = uint8_t(std::min(geometric(random), 255));
    inputs.push_back(skewed);
    for (const auto& input : inputs)
        for (size_t block : {size_t{1}, size_t{1000}, size_t{128 * 1024}}) {
            if (block == 1 && input.size() > 1000) continue;
            EXPECT_EQ(inflated(zlibLiterals(input, block), input.size()), input)
                << input.size() << " bytes in blocks of " << block;
        }
}

// A large block codes from the counts of some of its runs of bytes: a byte value found only
// between them still gets a code, and the stream reads back.
TEST(ZlibLiterals, BytesOutsideTheCountedRunsAreCodedToo) {
    std::vector<uint8_t> data(256 * 1024);
    for (size_t i = 0; i < data.size(); ++i) data[i] = uint8_t(i % 7);
    for (size_t at = 5000; at < data.size(); at += 16 * 1024)  // between the counted runs
        for (unsigned v = 7; v < 256; ++v) data[at + v] = uint8_t(v);
    for (size_t block : {size_t{64 * 1024}, size_t{128 * 1024}, data.size()})
        EXPECT_EQ(inflated(zlibLiterals(data, block), data.size()), data) << "blocks of " << block;
}

// One stream written block by block is what zlibLiterals writes for those blocks.
TEST(ZlibWriter, BlocksWrittenInPiecesMakeOneStream) {
    std::mt19937 random(13);
    std::vector<uint8_t> data(200000);
    std::geometric_distribution<int> geometric(0.3);
    for (uint8_t& b : data) b = uint8_t(std::min(geometric(random), 255));
    std::vector<uint8_t> out(ZlibWriter::bound(data.size(), 4));
    ZlibWriter writer(out.data());
    for (size_t at = 0; at < data.size(); at += 50000)
        writer.block(std::span(data).subspan(at, 50000), at + 50000 == data.size());
    out.resize(size_t(writer.finish() - out.data()));
    EXPECT_EQ(out, zlibLiterals(data, 50000));
    EXPECT_EQ(inflated(out, data.size()), data);
}

// A code made by the caller from a sample (every value counted at least once, as the PNG
// encoder makes it), used for literals in pieces of odd sizes: the pairs' table and the
// bytes coded one by one at each piece's end make one stream that zlib reads back.
TEST(ZlibWriter, OneCodeForLiteralsInPiecesOfAnySize) {
    std::mt19937 random(17);
    std::vector<uint8_t> data(150001);
    std::geometric_distribution<int> geometric(0.2);
    for (uint8_t& b : data) b = uint8_t(std::min(geometric(random), 255));
    std::array<uint32_t, 256> counts{};
    countBytes(std::span(data).first(1000), counts);
    for (uint32_t& c : counts) c = c + 1;
    const LiteralCode code(counts);
    std::vector<uint8_t> out(ZlibWriter::bound(data.size(), 1));
    ZlibWriter writer(out.data());
    writer.begin(code, true);
    for (size_t at = 0, piece = 1; at < data.size(); at += piece, piece = piece * 3 + 1)
        writer.literals(std::span(data).subspan(at, std::min(piece, data.size() - at)));
    writer.end();
    out.resize(size_t(writer.finish() - out.data()));
    EXPECT_EQ(inflated(out, data.size()), data);
    EXPECT_LT(out.size(), data.size() * 55 / 100);  // entropy 3.6 bits a byte, a rough code
}

TEST(ZlibLiterals, CompressesSkewedBytesAndBarelyGrowsNoise) {
    std::mt19937 random(11);
    std::vector<uint8_t> skewed(200000), noise(200000);
    std::geometric_distribution<int> geometric(0.5);
    for (uint8_t& b : skewed) b = uint8_t(std::min(geometric(random), 255));
    for (uint8_t& b : noise) b = uint8_t(random());
    // Entropy of that distribution: 2 bits a byte; a Huffman code gets within a bit of it.
    EXPECT_LT(zlibLiterals(skewed).size(), skewed.size() * 3 / 8);
    EXPECT_LT(zlibLiterals(noise).size(), noise.size() * 101 / 100);
}

}  // namespace
}  // namespace crystals::deflate
