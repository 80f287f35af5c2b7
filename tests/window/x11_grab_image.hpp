// x11_grab's output read back as an image: what the X server shows in a window.
#pragma once

#include <filesystem>
#include <sstream>
#include <string>

#include "support/image_compare.hpp"
#include "support/process.hpp"

namespace crystals::test {

// x11_grab's output: "W H\n", then RGBA rows top-down; an empty image when it is not that.
inline Image readGrab(const std::filesystem::path& path) {
    const std::string bytes = readFile(path);
    Image image;
    std::istringstream header(bytes.substr(0, bytes.find('\n')));
    header >> image.width >> image.height;
    const size_t start = bytes.find('\n') + 1;
    if (start == 0 || bytes.size() - start != size_t(image.width) * image.height * 4) return {};
    image.rgba.assign(bytes.begin() + start, bytes.end());
    return image;
}

}  // namespace crystals::test
