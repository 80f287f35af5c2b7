// Whether a PNG file already on disk is a complete frame, as --skip-existing keeps one: every
// chunk whole with its CRC-32, the header of the size asked for in a format crystals writes
// (8-bit RGB or RGBA, not interlaced), IEND last, and the pixel data inflated in full (libdeflate,
// with the zlib Adler-32) to exactly the rows of that size, each with a valid filter type. That
// is all a decoder checks; only the unfiltering is left out, which cannot fail.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace crystals {

// What is wrong with `bytes` as a frame of width x height, in a few words ("truncated: no IEND
// chunk", "640x360, not 160x90"); nullopt when it is a complete frame.
std::optional<std::string> framePngProblem(std::span<const std::byte> bytes, uint32_t width,
                                           uint32_t height);

}  // namespace crystals
