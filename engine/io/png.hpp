// PNG output through the files layer's one output policy (files/destination.hpp): a file is
// written under a temporary name and renamed, so a failed or interrupted write never leaves a
// half-written picture.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>

#include "core/error.hpp"
#include "files/destination.hpp"
#include "io/png_text.hpp"

namespace crystals {

// rgba: width * height * 4 bytes, rows top to bottom unless `bottomUp` (then the first row in
// memory is the bottom of the picture, as Vulkan images in GL layout are). `text`: tEXt chunks
// (io/png_text.hpp), what drew the picture. Throws crystals::Error naming the path on failure.
void writePng(const std::filesystem::path& path, uint32_t width, uint32_t height,
              std::span<const uint8_t> rgba, bool bottomUp,
              std::span<const PngTextField> text = {});
// The same to a destination resolved before (checkWritable() below), named by its label: an
// output written more than once is not resolved again for each write.
void writePng(const files::Destination& destination, uint32_t width, uint32_t height,
              std::span<const uint8_t> rgba, bool bottomUp,
              std::span<const PngTextField> text = {});

// The same of rows already filtered by io/png_encode's filterPngRows.
void writeFilteredPng(const std::filesystem::path& path, uint32_t width, uint32_t height,
                      std::span<const uint8_t> filtered, std::span<const PngTextField> text = {});

// A PNG refused because its destination is a terminal: how the output was named, not what the
// files allow (the app words it as a usage error).
class TerminalRefused : public Error {
  public:
    using Error::Error;
};

// Fails early (crystals::Error naming the path) when `path` cannot be created in its folder;
// TerminalRefused when it leads to a terminal. Returns the destination it resolved.
files::Destination checkWritable(const std::filesystem::path& path);

}  // namespace crystals
