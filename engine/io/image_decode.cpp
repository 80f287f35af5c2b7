#include "io/image_decode.hpp"

#include <cstring>
#include <limits>

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_FAILURE_USERMSG
#include <stb_image.h>

#include "core/error.hpp"

namespace crystals {

DecodedImage decodeImage(std::span<const std::byte> bytes, const std::string& label) {
    if (bytes.size() > static_cast<size_t>(std::numeric_limits<int>::max()))
        throw Error(label + ": image too large to decode");
    int w = 0, h = 0, channels = 0;
    stbi_uc* pixels = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                                            static_cast<int>(bytes.size()), &w, &h, &channels, 4);
    if (!pixels) throw Error(label + ": not a valid PNG image: " + stbi_failure_reason());
    DecodedImage image;
    image.width = static_cast<uint32_t>(w);
    image.height = static_cast<uint32_t>(h);
    image.rgba.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
    stbi_image_free(pixels);
    return image;
}

}  // namespace crystals
