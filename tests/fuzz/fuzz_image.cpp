// Fuzz target: PNG decoding (crystals::decodeImage), the path of cube faces and textures.
// What it accepts must hold exactly width * height RGBA8 pixels.
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/error.hpp"
#include "io/image_decode.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::span bytes(reinterpret_cast<const std::byte*>(data), size);
    try {
        const crystals::DecodedImage image = crystals::decodeImage(bytes, "fuzz.png");
        if (image.width == 0 || image.height == 0 ||
            image.rgba.size() != size_t{image.width} * image.height * 4)
            __builtin_trap();
    } catch (const crystals::Error&) {
    }
    return 0;
}
