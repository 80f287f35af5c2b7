// Where a window's frame lies in a compositor's screenshot: the compositor places a new
// window where it likes (Weston's desktop shell: at random, below its panel) and GLFW draws
// its own decorations around the surface, so the frame is found by its pixels. The match is
// then judged by the caller with the golden tolerance on the whole frame.
#pragma once

#include <optional>

#include "support/image_compare.hpp"

namespace crystals::test {

struct ScreenPoint {
    uint32_t x = 0, y = 0;  // the frame's top-left corner, from the screen's top left
};

// The position where every one of a grid of the frame's pixels is within the golden
// threshold of the screen's; nullopt if there is none.
std::optional<ScreenPoint> findFrame(const Image& screen, const Image& frame);

// The `width` x `height` rectangle of `image` at `at`, alpha set to 255.
Image cropOpaque(const Image& image, ScreenPoint at, uint32_t width, uint32_t height);

}  // namespace crystals::test
