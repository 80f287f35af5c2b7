// A screenshot: the pixels of a frame as the PNG writer takes them, from whichever image the
// output stage read back (the renderer's, rows bottom-up; or a swapchain image, top-down and
// perhaps BGRA).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "vk/handle.hpp"

namespace crystals {

struct Screenshot {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;  // rows top to bottom
};

// `pixels`: at least extent's rows of 4-byte pixels, bottom-up when `bottomUp`, each B, G, R, A
// when `bgra` (else R, G, B, A).
Screenshot screenshotOf(std::span<const uint8_t> pixels, VkExtent2D extent, bool bottomUp,
                        bool bgra);

}  // namespace crystals
