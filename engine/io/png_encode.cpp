#include "io/png_encode.hpp"

#include <libdeflate.h>

#include <bit>
#include <cstring>
#include <string>

#include "core/error.hpp"
#include "io/image_rows.hpp"
#include "io/zlib_literals.hpp"

namespace crystals {
namespace {

constexpr uint8_t kFilterSub = 1;

void putU32(std::vector<uint8_t>& out, uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(v >> shift));
}

// A chunk: length, type, data, CRC-32 over type and data.
void putChunk(std::vector<uint8_t>& out, const char (&type)[5], const uint8_t* data, size_t size) {
    putU32(out, static_cast<uint32_t>(size));
    const size_t typeAt = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data, data + size);
    putU32(out, libdeflate_crc32(0, out.data() + typeAt, 4 + size));
}

// Every alpha byte 255: the AND of all pixels, as words, keeps its top byte at 255 (a loop the
// compiler vectorises, unlike one that stops at the first translucent pixel).
bool opaque(std::span<const uint8_t> rgba) {
    uint32_t all = ~0u;
    for (size_t i = 0; i + 4 <= rgba.size(); i += 4) {
        uint32_t pixel;
        std::memcpy(&pixel, rgba.data() + i, 4);
        all &= pixel;
    }
    // RGBA in memory: alpha is the word's top byte on a little-endian machine.
    const uint32_t alpha = std::endian::native == std::endian::little ? all >> 24 : all & 0xff;
    return alpha == 0xff;
}

// Each row as PNG stores it: a filter byte, then every byte minus the same channel of the
// pixel to its left; Channels 3 (the alpha dropped) or 4. A constant channel count lets the
// compiler unroll the pixel loop: five times faster than a loop over the channels.
template <size_t Channels>
std::vector<uint8_t> subFiltered(uint32_t width, uint32_t height, std::span<const uint8_t> rgba,
                                 bool bottomUp) {
    const size_t srcRow = size_t{width} * 4, dstRow = size_t{width} * Channels;
    std::vector<uint8_t> rows((dstRow + 1) * height);
    for (uint32_t y = 0; y < height; ++y) {
        const uint8_t* src = rowFromTop(rgba, srcRow, height, y, bottomUp).data();
        uint8_t* dst = rows.data() + size_t{y} * (dstRow + 1);
        *dst++ = kFilterSub;
        for (size_t c = 0; c < Channels; ++c) dst[c] = src[c];
        for (size_t x = 1; x < width; ++x)
            for (size_t c = 0; c < Channels; ++c)
                dst[x * Channels + c] = static_cast<uint8_t>(src[x * 4 + c] - src[x * 4 - 4 + c]);
    }
    return rows;
}

}  // namespace

std::vector<uint8_t> encodePng(uint32_t width, uint32_t height, std::span<const uint8_t> rgba,
                               bool bottomUp) {
    if (width == 0 || height == 0 || width > 65535 || height > 65535)
        throw Error("invalid image size " + std::to_string(width) + "x" + std::to_string(height));
    const size_t expected = size_t{width} * 4 * height;
    if (rgba.size() != expected) {
        throw Error("expected " + std::to_string(expected) + " bytes of RGBA for " +
                    std::to_string(width) + "x" + std::to_string(height) + ", got " +
                    std::to_string(rgba.size()));
    }
    // An opaque image (every frame of the scene) is stored as RGB: a quarter less to deflate,
    // 2.5 times faster and 16% smaller than RGBA; any other alpha is kept.
    const bool rgb = opaque(rgba);
    const std::vector<uint8_t> rows = rgb ? subFiltered<3>(width, height, rgba, bottomUp)
                                          : subFiltered<4>(width, height, rgba, bottomUp);
    const std::vector<uint8_t> idat = deflate::zlibLiterals(rows);

    std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    png.reserve(idat.size() + 64);
    std::vector<uint8_t> header;
    putU32(header, width);
    putU32(header, height);
    // 8 bits, RGB (2) or RGBA (6), deflate, adaptive filters, no interlace.
    header.insert(header.end(), {8, static_cast<uint8_t>(rgb ? 2 : 6), 0, 0, 0});
    putChunk(png, "IHDR", header.data(), header.size());
    putChunk(png, "IDAT", idat.data(), idat.size());
    putChunk(png, "IEND", nullptr, 0);
    return png;
}

}  // namespace crystals
