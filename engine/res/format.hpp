// Constants of the RES version 1 layout (see docs/res-format.md) and of the checksum record
// this project adds inside it as an ordinary, reserved entry.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace res::format {

inline constexpr std::string_view magic = "RES";  // then one version byte
inline constexpr std::uint8_t version = 1;
inline constexpr std::size_t headerSize = 8;       // magic, version, u32 count
inline constexpr std::size_t entryFixedSize = 12;  // u32 name length, u32 size, u32 offset
inline constexpr std::size_t dataAlignment = 16;   // where our writer starts every entry's data
inline constexpr std::uint64_t maxOffset = 0xFFFF'FFFFu;

// Reserved entry holding CRC-32C checksums; never a user resource.
inline constexpr std::string_view checksumEntryName = ".res-checksums";
// Its data: "RCK" 0x01 | u32 entry count n | u32 CRC-32C of bytes [0, end of entry table) |
// n x u32 CRC-32C of each other entry's data, in table order. All big-endian.
inline constexpr std::string_view checksumMagic = "RCK";
inline constexpr std::uint8_t checksumVersion = 1;
inline constexpr std::size_t checksumHeaderSize = 12;

}  // namespace res::format
