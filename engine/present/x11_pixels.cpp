#include "present/x11_pixels.hpp"

#include <bit>
#include <cstring>

#include "io/image_rows.hpp"

namespace crystals {
namespace {

// One row; the loop is plain word arithmetic, which the compiler turns into SIMD.
template <bool RedFirst>
void convertRow(const uint8_t* src, uint32_t* dst, uint32_t width) {
    for (uint32_t x = 0; x < width; ++x) {
        uint32_t word;  // R | G << 8 | B << 16 | A << 24
        std::memcpy(&word, src + 4 * size_t(x), 4);
        if constexpr (std::endian::native == std::endian::big) word = __builtin_bswap32(word);
        dst[x] = RedFirst ? word & 0xffffffu
                          : (word & 0xff00u) | (word >> 16 & 0xffu) | (word & 0xffu) << 16;
    }
}

}  // namespace

void toX11Pixels(std::span<const uint8_t> rgba, uint32_t width, uint32_t height, bool redFirst,
                 uint32_t* out) {
    const size_t rowBytes = size_t(width) * 4;
    for (uint32_t y = 0; y < height; ++y) {
        const uint8_t* src = rowFromTop(rgba, rowBytes, height, y, true).data();
        uint32_t* dst = out + size_t(y) * width;
        if (redFirst)
            convertRow<true>(src, dst, width);
        else
            convertRow<false>(src, dst, width);
    }
}

}  // namespace crystals
