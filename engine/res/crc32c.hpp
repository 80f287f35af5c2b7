// CRC-32C (Castagnoli, reflected polynomial 0x82F63B78), as in iSCSI and ext4: slicing-by-8
// tables, and the SSE4.2 crc32 instruction where the CPU has it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace res {

// Chains: crc32c(b, crc32c(a)) == crc32c(a followed by b). crc32c({}) == 0.
std::uint32_t crc32c(std::span<const std::byte> data, std::uint32_t crc = 0);

namespace detail {
std::uint32_t crc32cPortable(std::span<const std::byte> data, std::uint32_t crc);
bool hasHardwareCrc32c();
std::uint32_t crc32cHardware(std::span<const std::byte> data, std::uint32_t crc);  // if has
}  // namespace detail

}  // namespace res
