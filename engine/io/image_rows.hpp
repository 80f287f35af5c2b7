// The one place rows are flipped on the CPU. Images in memory hold their rows top-down (PNG,
// X11, screenshots) or bottom-up (what the renderer reads back: GL order, see
// render/gl_conventions.hpp); readers of either count rows from the top.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace crystals {

// Row `y` counted from the top of an image of `height` rows of `rowBytes` bytes each, stored
// from `pixels` on, bottom-up when `bottomUp`. `pixels` may hold more than the image (a buffer
// grown for larger frames); y < height.
inline std::span<const uint8_t> rowFromTop(std::span<const uint8_t> pixels, size_t rowBytes,
                                           uint32_t height, uint32_t y, bool bottomUp) {
    const size_t stored = bottomUp ? height - 1 - y : y;
    return pixels.subspan(stored * rowBytes, rowBytes);
}

}  // namespace crystals
