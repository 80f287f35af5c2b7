#include "io/png_text.hpp"

#include <libdeflate.h>

#include <cstring>

#include "core/error.hpp"

namespace crystals {
namespace {

constexpr size_t kSignatureSize = 8, kIendSize = 12;
constexpr uint8_t kIend[kIendSize] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};

void putU32(std::vector<uint8_t>& out, uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(v >> shift));
}

uint32_t bigEndian32(const std::byte* p) {
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

bool printable(char c) {
    return c >= 0x20 && c <= 0x7e;
}

// PNG 1.2, 4.2.3.1: 1..79 Latin-1 characters, no leading, trailing or consecutive spaces.
void checkKey(const std::string& key) {
    bool fine = !key.empty() && key.size() <= 79 && key.front() != ' ' && key.back() != ' ' &&
                key.find("  ") == std::string::npos;
    for (char c : key) fine = fine && printable(c);
    if (!fine) throw Error("PNG text key \"" + key + "\": expected 1..79 printable characters");
}

}  // namespace

void addTextChunks(std::vector<uint8_t>& png, std::span<const PngTextField> fields) {
    if (png.size() < kSignatureSize + kIendSize ||
        std::memcmp(png.data() + png.size() - kIendSize, kIend, kIendSize) != 0)
        throw Error("PNG text: the encoded image does not end with IEND");
    std::vector<uint8_t> chunks;
    for (const PngTextField& field : fields) {
        checkKey(field.key);
        putU32(chunks, static_cast<uint32_t>(field.key.size() + 1 + field.value.size()));
        const size_t typeAt = chunks.size();
        chunks.insert(chunks.end(), {'t', 'E', 'X', 't'});
        chunks.insert(chunks.end(), field.key.begin(), field.key.end());
        chunks.push_back(0);
        for (char c : field.value) chunks.push_back(static_cast<uint8_t>(printable(c) ? c : '?'));
        putU32(chunks, libdeflate_crc32(0, chunks.data() + typeAt, chunks.size() - typeAt));
    }
    png.insert(png.end() - kIendSize, chunks.begin(), chunks.end());
}

std::vector<PngTextField> readTextChunks(std::span<const std::byte> bytes) {
    std::vector<PngTextField> fields;
    for (size_t at = kSignatureSize; bytes.size() >= at + 12;) {
        const uint32_t length = bigEndian32(&bytes[at]);
        if (length > bytes.size() - at - 12) break;
        const char* type = reinterpret_cast<const char*>(&bytes[at + 4]);
        if (std::memcmp(type, "IEND", 4) == 0) break;
        if (std::memcmp(type, "tEXt", 4) == 0) {
            const std::string data(type + 4, length);
            const size_t nul = data.find('\0');
            if (nul != std::string::npos)
                fields.push_back({data.substr(0, nul), data.substr(nul + 1)});
        }
        at += 12 + size_t{length};
    }
    return fields;
}

}  // namespace crystals
