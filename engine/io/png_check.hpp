// Whether a PNG file already on disk is a complete frame, as --skip-existing keeps one: the
// signature, every chunk whole with a matching CRC-32 (over every byte the encoder wrote, the
// compressed pixels included), the header of the size asked for in a format crystals writes
// (8-bit RGB or RGBA, not interlaced), the pixel data starting with a zlib header, IEND last and
// nothing after it. A file cut short or changed on disk fails; the pixel data are not inflated
// (their Adler-32 is not checked): inflating every frame costs a fifth of rendering it, against
// 0.2 ms per 1280x720 frame for the CRCs (docs/rendering.md). A file another program wrote with
// matching CRCs over a broken deflate stream would pass: crystals' own encoder is tested by
// inflating what it writes.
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
