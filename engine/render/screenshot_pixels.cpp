#include "render/screenshot_pixels.hpp"

#include <algorithm>

#include "io/image_rows.hpp"

namespace crystals {

Screenshot screenshotOf(std::span<const uint8_t> pixels, VkExtent2D extent, bool bottomUp,
                        bool bgra) {
    Screenshot shot{extent.width, extent.height, {}};
    const size_t rowBytes = size_t(extent.width) * 4;
    shot.rgba.resize(rowBytes * extent.height);
    for (uint32_t y = 0; y < extent.height; ++y) {
        const std::span<const uint8_t> src =
            rowFromTop(pixels, rowBytes, extent.height, y, bottomUp);
        uint8_t* dst = shot.rgba.data() + size_t(y) * rowBytes;
        if (!bgra) {
            std::copy(src.begin(), src.end(), dst);
            continue;
        }
        for (size_t x = 0; x < rowBytes; x += 4) {
            dst[x + 0] = src[x + 2];
            dst[x + 1] = src[x + 1];
            dst[x + 2] = src[x + 0];
            dst[x + 3] = src[x + 3];
        }
    }
    return shot;
}

}  // namespace crystals
