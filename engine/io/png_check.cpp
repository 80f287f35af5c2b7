#include "io/png_check.hpp"

#include <libdeflate.h>

#include <cstring>
#include <vector>

namespace crystals {
namespace {

constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

uint32_t bigEndian32(const std::byte* p) {
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

// What the chunks hold: the header's fields and the IDAT data in order.
struct Chunks {
    uint32_t width = 0, height = 0;
    uint8_t depth = 0, colour = 0, interlace = 0;
    bool header = false, end = false;
    std::vector<std::span<const std::byte>> idat;
};

std::optional<std::string> readHeader(std::span<const std::byte> data, Chunks& c) {
    if (data.size() != 13) return "an IHDR chunk of " + std::to_string(data.size()) + " bytes";
    c.width = bigEndian32(data.data());
    c.height = bigEndian32(data.data() + 4);
    c.depth = uint8_t(data[8]);
    c.colour = uint8_t(data[9]);
    c.interlace = uint8_t(data[12]);
    if (data[10] != std::byte{0} || data[11] != std::byte{0})
        return "an unknown compression or filter method in IHDR";
    c.header = true;
    return std::nullopt;
}

// One chunk at `at`: checked, recorded in `c`, `at` moved past it.
std::optional<std::string> readChunk(std::span<const std::byte> bytes, size_t& at, Chunks& c) {
    if (bytes.size() - at < 12) return std::string("truncated: it ends inside a chunk header");
    const uint32_t length = bigEndian32(&bytes[at]);
    const std::string type(reinterpret_cast<const char*>(&bytes[at + 4]), 4);
    if (length > bytes.size() - at - 12)
        return "truncated: chunk " + type + " needs " + std::to_string(length) +
               " bytes of data, the file has " + std::to_string(bytes.size() - at - 12) +
               " after its header";
    const uint32_t crc = libdeflate_crc32(0, &bytes[at + 4], 4 + size_t{length});
    if (crc != bigEndian32(&bytes[at + 8 + length]))
        return "chunk " + type + " is corrupt (its CRC-32 does not match)";
    const std::span<const std::byte> data = bytes.subspan(at + 8, length);
    at += 12 + size_t{length};
    if (!c.header && type != "IHDR") return "the first chunk is " + type + ", not IHDR";
    if (type == "IHDR") return c.header ? "a second IHDR chunk" : readHeader(data, c);
    if (type == "IDAT") {
        c.idat.push_back(data);
        return std::nullopt;
    }
    if (type == "IEND") {
        c.end = true;
        return std::nullopt;
    }
    // Ancillary chunks (a lower-case first letter) are allowed; no other critical one.
    if (type[0] >= 'A' && type[0] <= 'Z') return "an unexpected critical chunk " + type;
    return std::nullopt;
}

std::optional<std::string> checkFormat(const Chunks& c, uint32_t width, uint32_t height) {
    if (c.width != width || c.height != height)
        return std::to_string(c.width) + "x" + std::to_string(c.height) + ", not " +
               std::to_string(width) + "x" + std::to_string(height);
    if (c.depth != 8 || (c.colour != 2 && c.colour != 6) || c.interlace != 0)
        return "bit depth " + std::to_string(c.depth) + ", colour type " +
               std::to_string(c.colour) + (c.interlace ? ", interlaced" : "") +
               ": not the 8-bit RGB or RGBA, not interlaced, that crystals writes";
    return std::nullopt;
}

// The pixel data start with a zlib header (RFC 1950): deflate, no preset dictionary, its check
// bits right.
std::optional<std::string> checkZlibHeader(const Chunks& c) {
    std::vector<uint8_t> head;
    for (const auto& part : c.idat)
        for (size_t i = 0; i < part.size() && head.size() < 2; ++i)
            head.push_back(uint8_t(part[i]));
    if (head.size() < 2 || (head[0] & 0x0f) != 8 || (head[0] >> 4) > 7 || (head[1] & 0x20) != 0 ||
        (head[0] * 256 + head[1]) % 31 != 0)
        return std::string("the pixel data do not start with a zlib header");
    return std::nullopt;
}

}  // namespace

std::optional<std::string> framePngProblem(std::span<const std::byte> bytes, uint32_t width,
                                           uint32_t height) {
    if (bytes.size() < sizeof kSignature || std::memcmp(bytes.data(), kSignature, 8) != 0)
        return bytes.empty() ? "empty" : "not a PNG file (no PNG signature)";
    Chunks c;
    size_t at = sizeof kSignature;
    while (at < bytes.size() && !c.end)
        if (auto problem = readChunk(bytes, at, c)) return problem;
    if (!c.end) return std::string("truncated: no IEND chunk");
    if (at != bytes.size()) return std::to_string(bytes.size() - at) + " bytes after IEND";
    if (auto problem = checkFormat(c, width, height)) return problem;
    if (c.idat.empty()) return std::string("no pixel data (no IDAT chunk)");
    return checkZlibHeader(c);
}

}  // namespace crystals
