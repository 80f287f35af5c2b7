// CRC-32C: eight 256-entry tables built at compile time (slicing-by-8, 8 bytes per step), and
// the SSE4.2 instruction (three interleaved streams) chosen at run time on x86-64. Both give
// the same result.
#include "res/crc32c.hpp"

#include <array>
#include <cstring>

#if defined(__x86_64__)
#include <nmmintrin.h>
#endif

namespace res {
namespace {

constexpr std::uint32_t polynomial = 0x82F6'3B78u;  // reflected Castagnoli

using Tables = std::array<std::array<std::uint32_t, 256>, 8>;

constexpr Tables makeTables() {
    Tables t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t c = i;
        for (int k = 0; k < 8; ++k) c = (c & 1u) ? (c >> 1) ^ polynomial : c >> 1;
        t[0][i] = c;
    }
    // t[k][i]: the CRC of byte i followed by k zero bytes.
    for (std::size_t k = 1; k < 8; ++k)
        for (std::size_t i = 0; i < 256; ++i)
            t[k][i] = (t[k - 1][i] >> 8) ^ t[0][t[k - 1][i] & 0xFFu];
    return t;
}

constexpr Tables tables = makeTables();

std::uint32_t load32le(const std::byte* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
           std::uint32_t(p[3]) << 24;
}

}  // namespace

namespace detail {

std::uint32_t crc32cPortable(std::span<const std::byte> data, std::uint32_t crc) {
    std::uint32_t c = ~crc;
    const std::byte* p = data.data();
    std::size_t n = data.size();
    for (; n >= 8; n -= 8, p += 8) {
        const std::uint32_t lo = load32le(p) ^ c;
        const std::uint32_t hi = load32le(p + 4);
        c = tables[7][lo & 0xFF] ^ tables[6][(lo >> 8) & 0xFF] ^ tables[5][(lo >> 16) & 0xFF] ^
            tables[4][lo >> 24] ^ tables[3][hi & 0xFF] ^ tables[2][(hi >> 8) & 0xFF] ^
            tables[1][(hi >> 16) & 0xFF] ^ tables[0][hi >> 24];
    }
    for (; n > 0; --n, ++p) c = (c >> 8) ^ tables[0][(c ^ std::uint32_t(*p)) & 0xFF];
    return ~c;
}

#if defined(__x86_64__)
bool hasHardwareCrc32c() {
    static const bool has = __builtin_cpu_supports("sse4.2");
    return has;
}

namespace {

// The crc32 instruction has a latency of 3 cycles and a throughput of 1: three independent
// streams over adjacent blocks run about three times faster, then are combined. The register
// update is linear, so crc(s, a || b) = shift(crc(s, a)) ^ crc(0, b), where shift feeds
// `block` zero bytes; shift is tabulated per byte of the register.
constexpr std::size_t block = 4096;

__attribute__((target("sse4.2"))) std::uint64_t rawWords(std::uint64_t c, const std::byte* p,
                                                         std::size_t words) {
    for (std::size_t i = 0; i < words; ++i) {
        std::uint64_t word;
        std::memcpy(&word, p + 8 * i, 8);  // little-endian load, no alignment needed
        c = _mm_crc32_u64(c, word);
    }
    return c;
}

struct ShiftTables {
    std::array<std::array<std::uint32_t, 256>, 4> t{};
    ShiftTables() {
        static const std::array<std::byte, block> zeros{};
        std::array<std::uint32_t, 32> basis{};
        for (int bit = 0; bit < 32; ++bit)
            basis[bit] = static_cast<std::uint32_t>(
                rawWords(std::uint64_t{1} << bit, zeros.data(), block / 8));
        for (int j = 0; j < 4; ++j)
            for (unsigned v = 0; v < 256; ++v) {
                std::uint32_t x = 0;
                for (int k = 0; k < 8; ++k)
                    if (v & (1u << k)) x ^= basis[8 * j + k];
                t[j][v] = x;
            }
    }
    std::uint32_t shift(std::uint32_t x) const {
        return t[0][x & 0xFF] ^ t[1][(x >> 8) & 0xFF] ^ t[2][(x >> 16) & 0xFF] ^ t[3][x >> 24];
    }
};

}  // namespace

__attribute__((target("sse4.2"))) std::uint32_t crc32cHardware(std::span<const std::byte> data,
                                                               std::uint32_t crc) {
    static const ShiftTables shifts;
    std::uint64_t c = ~crc;
    const std::byte* p = data.data();
    std::size_t n = data.size();
    for (; n >= 3 * block; n -= 3 * block, p += 3 * block) {
        std::uint64_t c0 = c, c1 = 0, c2 = 0;
        for (std::size_t i = 0; i < block; i += 8) {
            std::uint64_t w0, w1, w2;
            std::memcpy(&w0, p + i, 8);
            std::memcpy(&w1, p + block + i, 8);
            std::memcpy(&w2, p + 2 * block + i, 8);
            c0 = _mm_crc32_u64(c0, w0);
            c1 = _mm_crc32_u64(c1, w1);
            c2 = _mm_crc32_u64(c2, w2);
        }
        c = shifts.shift(shifts.shift(static_cast<std::uint32_t>(c0)) ^
                         static_cast<std::uint32_t>(c1)) ^
            static_cast<std::uint32_t>(c2);
    }
    c = rawWords(c, p, n / 8);
    p += n / 8 * 8;
    n %= 8;
    auto c32 = static_cast<std::uint32_t>(c);
    for (; n > 0; --n, ++p) c32 = _mm_crc32_u8(c32, static_cast<unsigned char>(*p));
    return ~c32;
}
#else
bool hasHardwareCrc32c() {
    return false;
}
std::uint32_t crc32cHardware(std::span<const std::byte> data, std::uint32_t crc) {
    return crc32cPortable(data, crc);
}
#endif

}  // namespace detail

std::uint32_t crc32c(std::span<const std::byte> data, std::uint32_t crc) {
    return detail::hasHardwareCrc32c() ? detail::crc32cHardware(data, crc)
                                       : detail::crc32cPortable(data, crc);
}

}  // namespace res
