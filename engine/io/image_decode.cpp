// PNG decoding to RGBA8 through libspng, from bytes in memory. spng checks every chunk's CRC and
// the zlib stream's Adler-32 (stb_image checks neither), so a corrupted file is an error naming
// `label`, not a picture with wrong pixels.
#include "io/image_decode.hpp"

#include <memory>

#include <spng.h>

#include "core/error.hpp"

namespace crystals {
namespace {

// Beyond any cube face or texture we load; spng refuses larger headers before allocating.
constexpr uint32_t kMaxSide = 16384;

struct ContextFree {
    void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};

void check(int result, const std::string& label) {
    if (result == 0) return;
    std::string why = spng_strerror(result);
    // What a flipped byte in the pixel data gives: inflate fails, or its Adler-32 does not match.
    if (result == SPNG_EZLIB) why += " (corrupt compressed pixel data or a wrong zlib Adler-32)";
    throw Error(label + ": not a valid PNG image: " + why);
}

// Deflate expands at most 1032 times (258-byte matches of 2 bits each, RFC 1951), so a header
// promising more pixel bytes than that from the whole file is a lie: refused before the
// decoded image is allocated (a 33-byte file once asked for 320 MB).
void checkPlausibleSize(const spng_ihdr& ihdr, size_t fileSize, const std::string& label) {
    constexpr uint64_t kMaxDeflateRatio = 1032;
    const unsigned channels = ihdr.color_type == SPNG_COLOR_TYPE_TRUECOLOR         ? 3
                              : ihdr.color_type == SPNG_COLOR_TYPE_GRAYSCALE_ALPHA ? 2
                              : ihdr.color_type == SPNG_COLOR_TYPE_TRUECOLOR_ALPHA ? 4
                                                                                   : 1;
    const uint64_t rowBytes = (uint64_t{ihdr.width} * channels * ihdr.bit_depth + 7) / 8;
    const uint64_t pixelBytes = rowBytes * ihdr.height;
    if (pixelBytes > kMaxDeflateRatio * fileSize)
        throw Error(label + ": not a valid PNG image: the header says " +
                    std::to_string(ihdr.width) + "x" + std::to_string(ihdr.height) + " (" +
                    std::to_string(pixelBytes) + " bytes of pixels), more than the file's " +
                    std::to_string(fileSize) + " bytes can hold compressed");
}

using Context = std::unique_ptr<spng_ctx, ContextFree>;

// A decoder over `bytes`, its header read into `ihdr`.
Context openPng(std::span<const std::byte> bytes, const std::string& label, spng_ihdr& ihdr) {
    Context ctx(spng_ctx_new(0));
    if (!ctx) throw Error(label + ": out of memory for the PNG decoder");
    // Critical and ancillary chunks alike: a bad CRC is an error (spng's default, made explicit).
    check(spng_set_crc_action(ctx.get(), SPNG_CRC_ERROR, SPNG_CRC_ERROR), label);
    check(spng_set_image_limits(ctx.get(), kMaxSide, kMaxSide), label);
    check(spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size()), label);
    check(spng_get_ihdr(ctx.get(), &ihdr), label);
    return ctx;
}

}  // namespace

ImageSize readImageSize(std::span<const std::byte> bytes, const std::string& label) {
    spng_ihdr ihdr{};
    openPng(bytes, label, ihdr);
    return {ihdr.width, ihdr.height};
}

namespace {

// The decoder of `bytes` with its header checked, and the RGBA8 size of its pixels.
Context openForDecode(std::span<const std::byte> bytes, const std::string& label, spng_ihdr& ihdr,
                      size_t& size) {
    Context ctx = openPng(bytes, label, ihdr);
    checkPlausibleSize(ihdr, bytes.size(), label);
    check(spng_decoded_image_size(ctx.get(), SPNG_FMT_RGBA8, &size), label);
    return ctx;
}

void decodeTo(spng_ctx* ctx, const std::string& label, std::span<uint8_t> out) {
    // SPNG_DECODE_TRNS: a tRNS chunk becomes alpha, as stb_image did.
    check(spng_decode_image(ctx, out.data(), out.size(), SPNG_FMT_RGBA8, SPNG_DECODE_TRNS), label);
}

}  // namespace

DecodedImage decodeImage(std::span<const std::byte> bytes, const std::string& label) {
    spng_ihdr ihdr{};
    size_t size = 0;
    const Context ctx = openForDecode(bytes, label, ihdr, size);
    DecodedImage image;
    image.width = ihdr.width;
    image.height = ihdr.height;
    image.rgba.resize(size);
    decodeTo(ctx.get(), label, image.rgba);
    return image;
}

ImageSize decodeImageInto(std::span<const std::byte> bytes, const std::string& label,
                          std::span<uint8_t> out) {
    spng_ihdr ihdr{};
    size_t size = 0;
    const Context ctx = openForDecode(bytes, label, ihdr, size);
    if (size != out.size())
        throw Error(label + ": " + std::to_string(ihdr.width) + "x" + std::to_string(ihdr.height) +
                    " decodes to " + std::to_string(size) + " bytes of RGBA8, expected " +
                    std::to_string(out.size()));
    decodeTo(ctx.get(), label, out);
    return {ihdr.width, ihdr.height};
}

}  // namespace crystals
