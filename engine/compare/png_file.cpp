#include "compare/png_file.hpp"

#include "core/error.hpp"
#include "files/error.hpp"
#include "files/read.hpp"
#include "io/image_decode.hpp"

namespace crystals::compare {
namespace {

// A frame of 16384x16384 RGBA deflated as literals is about 1.1 GB; a PNG that crystals
// compares is far less.
constexpr uint64_t kMaxFileBytes = uint64_t{1} << 30;

const char* colourName(uint8_t type) {
    switch (type) {
        case 0:
            return "grey";
        case 2:
            return "RGB";
        case 3:
            return "palette";
        case 4:
            return "grey+alpha";
        case 6:
            return "RGBA";
    }
    return "unknown colour type";
}

std::vector<std::byte> readFile(const std::filesystem::path& path) {
    try {
        return files::readRegularFile(path, kMaxFileBytes);
    } catch (const files::Error& e) {
        throw Error(e.what());
    }
}

}  // namespace

PngFile loadPngFile(const std::filesystem::path& path) {
    PngFile file;
    file.bytes = readFile(path);
    DecodedImage decoded = decodeImage(file.bytes, path.string());  // checks the header first
    file.image = {decoded.width, decoded.height, std::move(decoded.rgba)};
    // IHDR follows the 8-byte signature and the chunk's 8-byte head: depth, then colour type.
    file.bitDepth = int(file.bytes[24]);
    file.colour = colourName(uint8_t(file.bytes[25]));
    file.text = readTextChunks(file.bytes);
    return file;
}

Image loadImage(const std::filesystem::path& path) {
    return std::move(loadPngFile(path).image);
}

}  // namespace crystals::compare
