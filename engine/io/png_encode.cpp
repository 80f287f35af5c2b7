#include "io/png_encode.hpp"

#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <memory>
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

// A row as PNG stores it: a filter byte, then every byte minus the same channel of the pixel
// to its left; Channels 3 (the alpha dropped) or 4. The differences are taken over whole
// RGBA words into `diff` (a loop of byte subtractions the compiler vectorises), then the
// pixels are packed to three bytes each with overlapping 4-byte copies: three times faster
// than a loop over the channels of each pixel.
template <size_t Channels>
void subFilteredRow(const uint8_t* src, uint8_t* dst, uint32_t width, uint8_t* diff) {
    const size_t bytes = size_t{width} * 4;
    for (size_t i = 0; i < 4; ++i) diff[i] = src[i];
    for (size_t i = 4; i < bytes; ++i) diff[i] = static_cast<uint8_t>(src[i] - src[i - 4]);
    *dst++ = kFilterSub;
    if constexpr (Channels == 4) {
        std::memcpy(dst, diff, bytes);
    } else {
        // Two pixels a step: their six bytes joined in one word, stored as eight, the last two
        // overwritten by the next step; `dst` has room for the last step's (the caller's
        // buffer ends two bytes later).
        size_t x = 0;
        for (; x + 2 <= width; x += 2) {
            uint64_t two;
            std::memcpy(&two, diff + x * 4, 8);
            const uint64_t packed = (two & 0xffffffu) | ((two >> 8) & 0xffffff000000u);
            std::memcpy(dst + x * 3, &packed, 8);
        }
        if (x < width) std::memcpy(dst + x * 3, diff + x * 4, 4);
    }
}

// Memory a thread encodes into, kept from one call to the next: fresh pages for each frame
// (a zlib stream's bound is 4 MiB at 1280x720) cost more in page faults than the coding of
// the bytes written into them. Only the pages written are ever resident.
class Scratch {
  public:
    uint8_t* get(size_t bytes) {
        if (bytes > size_) {
            data_.reset(new uint8_t[bytes]);  // left uninitialised: only what is written is read
            size_ = bytes;
        }
        return data_.get();
    }

  private:
    std::unique_ptr<uint8_t[]> data_;
    size_t size_ = 0;
};

// The literal code is made from the counts of every kSampleRowEvery-th row (from the top).
constexpr uint32_t kSampleRowEvery = 4;

// Those counts scaled to the whole picture; every byte value gets a code, those not in the
// sample the longest.
std::array<uint32_t, 256> sampledCounts(std::array<uint32_t, 256> counts) {
    for (uint32_t& c : counts)
        c = uint32_t(std::min<uint64_t>(uint64_t{c} * kSampleRowEvery + 1, UINT32_MAX));
    return counts;
}

size_t filteredRowBytes(uint32_t width, bool rgb) {
    return 1 + size_t{width} * (rgb ? 3 : 4);
}

// The zlib stream of the filtered rows, in this thread's scratch memory (valid until its next
// call), as one deflate block with one literal code. The code comes first from the counts of
// every kSampleRowEvery-th row, filtered on their own: building a code's tables costs about
// as much as coding 40,000 bytes, so one for the whole picture rather than one per block. Then
// the rows are filtered a block at a time (about 128 KiB, whole rows) into one small buffer
// and coded from there while it is in the cache: no buffer of the whole filtered image,
// whose trips to memory cost as much as the coding.
std::span<const uint8_t> filteredStream(uint32_t width, uint32_t height,
                                        std::span<const uint8_t> rgba, bool bottomUp, bool rgb) {
    constexpr size_t kBlockBytes = 128 * 1024;
    const size_t srcRow = size_t{width} * 4, row = 1 + size_t{width} * (rgb ? 3 : 4);
    const uint32_t rowsPerBlock = static_cast<uint32_t>(std::max<size_t>(1, kBlockBytes / row));
    thread_local Scratch stream, rows, diff;
    uint8_t* const out = stream.get(deflate::ZlibWriter::bound(row * height, 1));
    uint8_t* const block = rows.get(row * rowsPerBlock + 2);
    uint8_t* const differences = diff.get(srcRow);
    const auto filter = [&](uint32_t y, uint8_t* dst) {
        const uint8_t* src = rowFromTop(rgba, srcRow, height, y, bottomUp).data();
        rgb ? subFilteredRow<3>(src, dst, width, differences)
            : subFilteredRow<4>(src, dst, width, differences);
    };
    std::array<uint32_t, 256> counts{};
    for (uint32_t y = 0; y < height; y += kSampleRowEvery) {
        filter(y, block);
        deflate::countBytes({block, row}, counts);
    }
    const deflate::LiteralCode code(sampledCounts(counts));
    deflate::ZlibWriter writer(out);
    writer.begin(code, true);
    for (uint32_t y0 = 0; y0 < height; y0 += rowsPerBlock) {
        const uint32_t n = std::min(rowsPerBlock, height - y0);
        for (uint32_t y = y0; y < y0 + n; ++y) filter(y, block + size_t{y - y0} * row);
        writer.literals({block, n * row});
    }
    writer.end();
    return {out, writer.finish()};
}

// Throws crystals::Error for a size of 0 or over 65535, or a buffer of the wrong size.
void checkSize(uint32_t width, uint32_t height, size_t rgbaBytes) {
    if (width == 0 || height == 0 || width > 65535 || height > 65535)
        throw Error("invalid image size " + std::to_string(width) + "x" + std::to_string(height));
    const size_t expected = size_t{width} * 4 * height;
    if (rgbaBytes != expected) {
        throw Error("expected " + std::to_string(expected) + " bytes of RGBA for " +
                    std::to_string(width) + "x" + std::to_string(height) + ", got " +
                    std::to_string(rgbaBytes));
    }
}

// The PNG file of the zlib stream `idat` into `png`, its bytes replaced, its capacity kept.
void assemble(uint32_t width, uint32_t height, bool rgb, std::span<const uint8_t> idat,
              std::vector<uint8_t>& png) {
    png.assign({0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
    png.reserve(idat.size() + 64);
    std::vector<uint8_t> header;
    putU32(header, width);
    putU32(header, height);
    // 8 bits, RGB (2) or RGBA (6), deflate, adaptive filters, no interlace.
    header.insert(header.end(), {8, static_cast<uint8_t>(rgb ? 2 : 6), 0, 0, 0});
    putChunk(png, "IHDR", header.data(), header.size());
    putChunk(png, "IDAT", idat.data(), idat.size());
    putChunk(png, "IEND", nullptr, 0);
}

}  // namespace

void encodePng(uint32_t width, uint32_t height, std::span<const uint8_t> rgba, bool bottomUp,
               std::vector<uint8_t>& png) {
    checkSize(width, height, rgba.size());
    // An opaque image (every frame of the scene) is stored as RGB: a quarter less to deflate,
    // 2.5 times faster and 16% smaller than RGBA; any other alpha is kept.
    const bool rgb = opaque(rgba);
    assemble(width, height, rgb, filteredStream(width, height, rgba, bottomUp, rgb), png);
}

void filterPngRows(uint32_t width, uint32_t height, std::span<const uint8_t> rgba, bool bottomUp,
                   std::vector<uint8_t>& filtered) {
    checkSize(width, height, rgba.size());
    const bool rgb = opaque(rgba);
    const size_t srcRow = size_t{width} * 4, row = filteredRowBytes(width, rgb);
    thread_local Scratch diff;
    uint8_t* const differences = diff.get(srcRow);
    filtered.resize(row * height + 2);  // room for the last row's wider store
    for (uint32_t y = 0; y < height; ++y) {
        const uint8_t* src = rowFromTop(rgba, srcRow, height, y, bottomUp).data();
        uint8_t* dst = filtered.data() + size_t{y} * row;
        rgb ? subFilteredRow<3>(src, dst, width, differences)
            : subFilteredRow<4>(src, dst, width, differences);
    }
    filtered.resize(row * height);
}

void encodeFilteredPng(uint32_t width, uint32_t height, std::span<const uint8_t> filtered,
                       std::vector<uint8_t>& png) {
    checkSize(width, height, size_t{width} * 4 * height);
    const bool rgb = filtered.size() == filteredRowBytes(width, true) * height;
    const size_t row = filteredRowBytes(width, rgb);
    if (filtered.size() != row * height)
        throw Error("expected " + std::to_string(row * height) + " bytes of filtered rows for " +
                    std::to_string(width) + "x" + std::to_string(height) + ", got " +
                    std::to_string(filtered.size()));
    std::array<uint32_t, 256> counts{};
    for (uint32_t y = 0; y < height; y += kSampleRowEvery)
        deflate::countBytes(filtered.subspan(size_t{y} * row, row), counts);
    const deflate::LiteralCode code(sampledCounts(counts));
    thread_local Scratch stream;
    uint8_t* const out = stream.get(deflate::ZlibWriter::bound(filtered.size(), 1));
    deflate::ZlibWriter writer(out);
    writer.begin(code, true);
    writer.literals(filtered);
    writer.end();
    assemble(width, height, rgb, {out, writer.finish()}, png);
}

std::vector<uint8_t> encodePng(uint32_t width, uint32_t height, std::span<const uint8_t> rgba,
                               bool bottomUp) {
    std::vector<uint8_t> png;
    encodePng(width, height, rgba, bottomUp, png);
    return png;
}

}  // namespace crystals
