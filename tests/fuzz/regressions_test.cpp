// Findings of the fuzz targets (tests/fuzz/regressions/) that replaying alone would not catch:
// inputs that once ran slowly or used unbounded memory, rather than crashing.
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/image_decode.hpp"

namespace {

std::vector<std::byte> readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::vector<std::byte> bytes(std::filesystem::file_size(path));
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    EXPECT_TRUE(in) << path;
    return bytes;
}

// A 33-byte PNG whose header says 8450x9473 16-bit grey: decodeImage allocated and cleared
// 320 MB for it before finding no pixel data (fuzz_image, 28 s under the fuzzer).
TEST(FuzzRegressions, ImageHeaderPromisingMorePixelsThanTheFileHoldsIsRefusedFirst) {
    const std::vector<std::byte> bytes = readFile(std::filesystem::path(CRYSTALS_FUZZ_REGRESSIONS) /
                                                  "image/huge_header_33_bytes.png");
    try {
        crystals::decodeImage(bytes, "huge.png");
        FAIL() << "decoded";
    } catch (const crystals::Error& e) {
        EXPECT_NE(std::string(e.what()).find("huge.png: not a valid PNG image: the header says "
                                             "8450x9473 (160093700 bytes of pixels), more than "
                                             "the file's 33 bytes can hold compressed"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
