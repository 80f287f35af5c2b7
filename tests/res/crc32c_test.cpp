// CRC-32C against published check values (RFC 3720 B.4, the "123456789" check), chaining,
// and agreement of the table and hardware paths.
#include <gtest/gtest.h>

#include <array>
#include <numeric>

#include "res/crc32c.hpp"
#include "support.hpp"

namespace {

std::uint32_t crcOf(std::span<const std::byte> b) {
    return res::crc32c(b);
}

TEST(Crc32c, CheckValue) {
    EXPECT_EQ(crcOf(restest::bytesOf("123456789")), 0xE306'9283u);
    EXPECT_EQ(res::detail::crc32cPortable(restest::bytesOf("123456789"), 0), 0xE306'9283u);
}

TEST(Crc32c, EmptyIsZero) {
    EXPECT_EQ(crcOf({}), 0u);
}

TEST(Crc32c, Rfc3720Vectors) {
    std::array<std::byte, 32> b{};
    EXPECT_EQ(crcOf(b), 0x8A91'36AAu);
    b.fill(std::byte{0xFF});
    EXPECT_EQ(crcOf(b), 0x62A8'AB43u);
    for (std::size_t i = 0; i < 32; ++i) b[i] = std::byte(i);
    EXPECT_EQ(crcOf(b), 0x46DD'794Eu);
    for (std::size_t i = 0; i < 32; ++i) b[i] = std::byte(31 - i);
    EXPECT_EQ(crcOf(b), 0x113F'DB5Cu);
}

TEST(Crc32c, ChainsAcrossSplits) {
    const auto data = restest::randomBytes(10'000, 7);
    const std::uint32_t whole = crcOf(data);
    for (std::size_t split : {0u, 1u, 7u, 8u, 9u, 4096u, 9999u, 10000u}) {
        const std::span<const std::byte> s(data);
        EXPECT_EQ(res::crc32c(s.subspan(split), res::crc32c(s.first(split))), whole) << split;
    }
}

TEST(Crc32c, PortableAndHardwareAgree) {
    if (!res::detail::hasHardwareCrc32c()) GTEST_SKIP() << "no SSE4.2 on this CPU";
    const auto data = restest::randomBytes(70'001, 3);
    const std::span<const std::byte> s(data);
    for (std::size_t offset : {0u, 1u, 3u, 5u})
        for (std::size_t len : {0u, 1u, 7u, 15u, 64u, 12'288u, 12'289u, 24'583u, 70'000u - 5u})
            EXPECT_EQ(res::detail::crc32cPortable(s.subspan(offset, len), 0x1234u),
                      res::detail::crc32cHardware(s.subspan(offset, len), 0x1234u))
                << offset << " " << len;
}

}  // namespace
