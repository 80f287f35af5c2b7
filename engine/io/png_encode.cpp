#include "io/png_encode.hpp"

#include <libdeflate.h>

#include <memory>
#include <string>

#include "core/error.hpp"

namespace crystals {
namespace {

constexpr int kDeflateLevel = 1;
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

// Each row as PNG stores it: a filter byte, then every byte minus the one a pixel to its left.
std::vector<uint8_t> subFiltered(uint32_t width, uint32_t height, std::span<const uint8_t> rgba,
                                 bool bottomUp) {
    const size_t rowBytes = size_t{width} * 4;
    std::vector<uint8_t> rows((rowBytes + 1) * height);
    for (uint32_t y = 0; y < height; ++y) {
        const uint8_t* src = rgba.data() + size_t{bottomUp ? height - 1 - y : y} * rowBytes;
        uint8_t* dst = rows.data() + size_t{y} * (rowBytes + 1);
        dst[0] = kFilterSub;
        for (size_t i = 0; i < 4; ++i) dst[1 + i] = src[i];
        for (size_t i = 4; i < rowBytes; ++i)
            dst[1 + i] = static_cast<uint8_t>(src[i] - src[i - 4]);
    }
    return rows;
}

struct FreeCompressor {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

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
    const std::vector<uint8_t> rows = subFiltered(width, height, rgba, bottomUp);
    const std::unique_ptr<libdeflate_compressor, FreeCompressor> compressor(
        libdeflate_alloc_compressor(kDeflateLevel));
    if (!compressor)
        throw Error("PNG encoding: libdeflate_alloc_compressor failed (out of memory)");
    std::vector<uint8_t> idat(libdeflate_zlib_compress_bound(compressor.get(), rows.size()));
    const size_t deflated = libdeflate_zlib_compress(compressor.get(), rows.data(), rows.size(),
                                                     idat.data(), idat.size());
    if (deflated == 0) throw Error("PNG encoding: libdeflate_zlib_compress failed");

    std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    png.reserve(deflated + 64);
    std::vector<uint8_t> header;
    putU32(header, width);
    putU32(header, height);
    header.insert(header.end(), {8, 6, 0, 0, 0});  // 8 bits, RGBA, deflate, filters, no interlace
    putChunk(png, "IHDR", header.data(), header.size());
    putChunk(png, "IDAT", idat.data(), deflated);
    putChunk(png, "IEND", nullptr, 0);
    return png;
}

}  // namespace crystals
