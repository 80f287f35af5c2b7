#include "screen_search.hpp"

#include <cstdlib>
#include <vector>

namespace crystals::test {
namespace {

bool near(const Image& a, size_t i, const Image& b, size_t j) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(int(a.rgba[i + c]) - int(b.rgba[j + c])) > kGoldenTolerance.perPixelThreshold)
            return false;
    return true;
}

}  // namespace

std::optional<ScreenPoint> findFrame(const Image& screen, const Image& frame) {
    if (frame.width == 0 || frame.height == 0 || frame.width > screen.width ||
        frame.height > screen.height)
        return std::nullopt;
    // A 9x9 grid over the frame, corners included.
    std::vector<std::pair<uint32_t, uint32_t>> probes;
    for (uint32_t gy = 0; gy < 9; ++gy)
        for (uint32_t gx = 0; gx < 9; ++gx)
            probes.emplace_back(gx * (frame.width - 1) / 8, gy * (frame.height - 1) / 8);
    for (uint32_t y = 0; y + frame.height <= screen.height; ++y)
        for (uint32_t x = 0; x + frame.width <= screen.width; ++x) {
            bool all = true;
            for (const auto& [px, py] : probes) {
                const size_t s = (size_t(y + py) * screen.width + x + px) * 4;
                const size_t f = (size_t(py) * frame.width + px) * 4;
                if (!near(screen, s, frame, f)) {
                    all = false;
                    break;
                }
            }
            if (all) return ScreenPoint{x, y};
        }
    return std::nullopt;
}

Image cropOpaque(const Image& image, ScreenPoint at, uint32_t width, uint32_t height) {
    Image out{width, height, std::vector<uint8_t>(size_t(width) * height * 4)};
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const size_t s = (size_t(at.y + y) * image.width + at.x + x) * 4;
            const size_t d = (size_t(y) * width + x) * 4;
            for (int c = 0; c < 3; ++c) out.rgba[d + c] = image.rgba[s + c];
            out.rgba[d + 3] = 255;
        }
    return out;
}

}  // namespace crystals::test
