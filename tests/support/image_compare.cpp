// The golden tests' side of the engine's comparison (engine/compare): loading, the shifted
// pictures the tolerance must refuse, and the failure images, written through crystals::writePng.
#include "support/image_compare.hpp"

#include <algorithm>

#include "compare/heat_map.hpp"
#include "compare/png_file.hpp"
#include "io/png.hpp"

namespace crystals::test {
namespace {

bool consistent(const Image& image) {
    return image.rgba.size() == size_t{image.width} * image.height * 4;
}

bool drawable(const Image& image) {
    return consistent(image) && image.width > 0 && image.height > 0;
}

}  // namespace

Image loadPng(const std::filesystem::path& path) {
    return compare::loadImage(path);
}

Image shifted(const Image& image, int levels) {
    Image out = image;
    for (size_t i = 0; i < out.rgba.size(); ++i)
        if (i % 4 != 3)
            out.rgba[i] = static_cast<uint8_t>(std::clamp(out.rgba[i] + levels, 0, 255));
    return out;
}

void writeFailureImages(const std::filesystem::path& dir, const std::string& name,
                        const Image& actual, const Image& expected) {
    std::filesystem::create_directories(dir);
    if (drawable(actual))
        writePng(dir / (name + ".actual.png"), actual.width, actual.height, actual.rgba, false);
    if (drawable(expected)) {
        writePng(dir / (name + ".expected.png"), expected.width, expected.height, expected.rgba,
                 false);
    }
    if (!drawable(actual) || !drawable(expected)) return;
    const Image heat = compare::heatMap(actual, expected, kGoldenTolerance.perPixelThreshold);
    writePng(dir / (name + ".diff.png"), heat.width, heat.height, heat.rgba, false);
}

}  // namespace crystals::test
