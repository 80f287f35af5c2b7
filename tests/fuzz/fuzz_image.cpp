// Fuzz target: PNG decoding (crystals::decodeImage), the path of cube faces and textures.
// What it accepts must hold exactly width * height RGBA8 pixels. The same bytes also go through
// --skip-existing's check of a frame on disk (io/png_check), at the header's size.
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/error.hpp"
#include "io/image_decode.hpp"
#include "io/png_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::span bytes(reinterpret_cast<const std::byte*>(data), size);
    try {
        const crystals::ImageSize header = crystals::readImageSize(bytes, "fuzz.png");
        (void)crystals::framePngProblem(bytes, header.width, header.height);
    } catch (const crystals::Error&) {
    }
    (void)crystals::framePngProblem(bytes, 64, 64);
    try {
        const crystals::DecodedImage image = crystals::decodeImage(bytes, "fuzz.png");
        if (image.width == 0 || image.height == 0 ||
            image.rgba.size() != size_t{image.width} * image.height * 4)
            __builtin_trap();
    } catch (const crystals::Error&) {
    }
    return 0;
}
