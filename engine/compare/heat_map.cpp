#include "compare/heat_map.hpp"

#include <algorithm>
#include <cstdlib>

namespace crystals::compare {
namespace {

uint8_t mix(int from, int to, double t) {
    return static_cast<uint8_t>(from + (to - from) * std::clamp(t, 0.0, 1.0) + 0.5);
}

// Rec. 601 luminance of an RGBA pixel, dimmed to a third.
uint8_t dimmedGrey(const uint8_t* p) {
    return static_cast<uint8_t>((299 * p[0] + 587 * p[1] + 114 * p[2]) / 3000);
}

}  // namespace

std::array<uint8_t, 3> heatColour(int difference, int threshold) {
    if (difference <= threshold) {
        const double t = threshold <= 1 ? 1.0 : double(difference - 1) / double(threshold - 1);
        return {0, mix(40, 230, t), mix(150, 255, t)};
    }
    const int top = std::max(4 * threshold, 32);
    const double t = double(difference - threshold - 1) / double(std::max(1, top - threshold - 1));
    return {255, mix(230, 0, t), 0};
}

Image heatMap(const Image& actual, const Image& expected, int threshold) {
    Image heat;
    heat.width = std::max(actual.width, expected.width);
    heat.height = std::max(actual.height, expected.height);
    heat.rgba.resize(size_t{heat.width} * heat.height * 4);
    for (uint32_t y = 0; y < heat.height; ++y) {
        for (uint32_t x = 0; x < heat.width; ++x) {
            uint8_t* out = &heat.rgba[(size_t{y} * heat.width + x) * 4];
            out[3] = 255;
            if (x >= actual.width || y >= actual.height || x >= expected.width ||
                y >= expected.height) {
                out[0] = 255, out[1] = 0, out[2] = 255;
                continue;
            }
            const uint8_t* a = &actual.rgba[(size_t{y} * actual.width + x) * 4];
            const uint8_t* e = &expected.rgba[(size_t{y} * expected.width + x) * 4];
            int largest = 0;
            for (int c = 0; c < 4; ++c)
                largest = std::max(largest, std::abs(int{a[c]} - int{e[c]}));
            if (largest == 0) {
                out[0] = out[1] = out[2] = dimmedGrey(e);
                continue;
            }
            const auto colour = heatColour(largest, threshold);
            std::copy(colour.begin(), colour.end(), out);
        }
    }
    return heat;
}

}  // namespace crystals::compare
