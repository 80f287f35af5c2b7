// io/image_decode: decodeImageInto() writes into memory given to it (a cube face's staging
// buffer) the pixels decodeImage() returns, and refuses memory of another size, naming the file.
#include "io/image_decode.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/png_encode.hpp"

namespace {

std::vector<std::byte> smallPng(uint32_t w, uint32_t h) {
    std::vector<uint8_t> rgba(size_t(w) * h * 4);
    for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = uint8_t(i * 37 + i / 7);
    for (size_t i = 3; i < rgba.size(); i += 4) rgba[i] = uint8_t(200 + i % 50);  // alpha kept
    const std::vector<uint8_t> png = crystals::encodePng(w, h, rgba, false);
    const auto* bytes = reinterpret_cast<const std::byte*>(png.data());
    return {bytes, bytes + png.size()};
}

TEST(ImageDecode, IntoGivenMemoryMatchesTheOwnedDecode) {
    const std::vector<std::byte> png = smallPng(13, 7);
    const crystals::DecodedImage owned = crystals::decodeImage(png, "face.png");
    std::vector<uint8_t> given(13 * 7 * 4, 0xee);
    const crystals::ImageSize size = crystals::decodeImageInto(png, "face.png", given);
    EXPECT_EQ(size.width, 13u);
    EXPECT_EQ(size.height, 7u);
    EXPECT_EQ(given, owned.rgba);
}

TEST(ImageDecode, IntoMemoryOfAnotherSizeIsRefusedNamingTheFile) {
    const std::vector<std::byte> png = smallPng(8, 8);
    for (const size_t bytes : {size_t(8 * 8 * 4 - 1), size_t(8 * 8 * 4 + 4)}) {
        std::vector<uint8_t> given(bytes, 0xee);
        try {
            crystals::decodeImageInto(png, "textures/skybox/top.png", given);
            ADD_FAILURE() << "no error for " << bytes << " bytes";
        } catch (const crystals::Error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("textures/skybox/top.png"), std::string::npos) << what;
            EXPECT_NE(what.find("8x8 decodes to 256 bytes"), std::string::npos) << what;
            EXPECT_NE(what.find("expected " + std::to_string(bytes)), std::string::npos) << what;
        }
        EXPECT_EQ(given, std::vector<uint8_t>(bytes, 0xee)) << "nothing written";
    }
}

}  // namespace
