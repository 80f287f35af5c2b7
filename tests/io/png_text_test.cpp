// Text chunks in our PNGs: written before IEND with valid CRCs (libspng decodes the file and
// reads them back), read back in order, bad keys refused, other bytes made printable.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/image_decode.hpp"
#include "io/png_check.hpp"
#include "io/png_encode.hpp"
#include "io/png_text.hpp"

namespace crystals {
namespace {

std::vector<uint8_t> encoded() {
    std::vector<uint8_t> rgba(4 * 3 * 4, 200);
    return encodePng(4, 3, rgba, false);
}

std::span<const std::byte> bytes(const std::vector<uint8_t>& v) {
    return std::as_bytes(std::span(v));
}

TEST(PngText, RoundTripThroughADecoder) {
    std::vector<uint8_t> png = encoded();
    const std::vector<PngTextField> fields = {{"Software", "crystals 1.0"},
                                              {"crystals.effects", "blur,invert"}};
    addTextChunks(png, fields);
    EXPECT_EQ(readTextChunks(bytes(png)), fields);
    const DecodedImage image = decodeImage(bytes(png), "test.png");  // every CRC checked
    EXPECT_EQ(image.width, 4u);
    EXPECT_EQ(framePngProblem(bytes(png), 4, 3), std::nullopt);  // --skip-existing keeps it
    EXPECT_TRUE(readTextChunks(bytes(encoded())).empty());
}

TEST(PngText, BadKeysAreRefusedAndValuesMadePrintable) {
    std::vector<uint8_t> png = encoded();
    for (const char* key : {"", " lead", "two  spaces", "tab\tkey"}) {
        const std::vector<PngTextField> bad = {{key, "v"}};
        EXPECT_THROW(addTextChunks(png, bad), Error) << key;
    }
    const std::vector<PngTextField> odd = {{"k", "caf\xc3\xa9\n"}};
    addTextChunks(png, odd);
    EXPECT_EQ(readTextChunks(bytes(png))[0].value, "caf???");
    std::vector<uint8_t> cut(png.begin(), png.end() - 1);
    EXPECT_THROW(addTextChunks(cut, odd), Error);
}

}  // namespace
}  // namespace crystals
