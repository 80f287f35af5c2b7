// A read-back frame as the pixels of an X11 ZPixmap image, in one pass: rows flipped (the
// renderer's are bottom-up, GL order; X images run top-down) and each pixel put in the
// visual's channel order, as 32-bit words in this machine's byte order.
#pragma once

#include <cstdint>
#include <span>

namespace crystals {

// `rgba`: width x height RGBA pixels, rows bottom-up (it may hold more: a grown buffer).
// `out`: width x height words, rows top-down; each is 0x00RRGGBB, or 0x00BBGGRR when
// `redFirst` (a visual whose red is the lowest byte). X windows keep no alpha: its byte is 0.
void toX11Pixels(std::span<const uint8_t> rgba, uint32_t width, uint32_t height, bool redFirst,
                 uint32_t* out);

}  // namespace crystals
