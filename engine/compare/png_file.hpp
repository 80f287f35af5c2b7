// A PNG file as --compare reads it: its pixels as 8-bit RGBA (libspng, every CRC checked), its
// bit depth and colour type, its text chunks (what drew it) and its bytes (copied into a
// report as they are).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "compare/image_compare.hpp"
#include "io/png_text.hpp"

namespace crystals::compare {

struct PngFile {
    Image image;
    int bitDepth = 8;
    std::string colour;  // "RGB", "RGBA", "grey", "grey+alpha", "palette"
    std::vector<PngTextField> text;
    std::vector<std::byte> bytes;
};

// Throws crystals::Error naming the path: missing, not a regular file, not a valid PNG.
PngFile loadPngFile(const std::filesystem::path& path);

// Loads a PNG's pixels only (the golden tests' loadPng).
Image loadImage(const std::filesystem::path& path);

}  // namespace crystals::compare
