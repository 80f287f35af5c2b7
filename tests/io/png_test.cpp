// PNG output: a round trip through stb_image, the bottom-up flip, and failures that name the
// path and leave neither a temporary file nor a clobbered target behind.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/png.hpp"
#include "support/temp_dir.hpp"

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

namespace fs = std::filesystem;

namespace crystals {
namespace {

class Png : public ::testing::Test {
  protected:
    // The folder's entries, to check that nothing was left behind.
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
        return names;
    }

    crystals::test::TempDir tempDir_;
    const fs::path dir_ = tempDir_.path();
};

// A 5x3 picture whose every byte is distinct enough to catch a swapped row or channel.
std::vector<uint8_t> pattern(uint32_t w, uint32_t h) {
    std::vector<uint8_t> rgba(size_t{w} * h * 4);
    for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<uint8_t>(i * 7 + 3);
    for (size_t p = 0; p < size_t{w} * h; ++p) rgba[p * 4 + 3] = static_cast<uint8_t>(255 - p);
    return rgba;
}

std::vector<uint8_t> load(const fs::path& path, int& w, int& h) {
    int channels = 0;
    stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (data == nullptr) return {};
    std::vector<uint8_t> pixels(data, data + size_t(w) * size_t(h) * 4);
    stbi_image_free(data);
    return pixels;
}

std::string readAll(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "no crystals::Error thrown";
    return {};
}

TEST_F(Png, RoundTrip) {
    const auto rgba = pattern(5, 3);
    const fs::path path = dir_ / "out.png";
    writePng(path, 5, 3, rgba, false);
    int w = 0, h = 0;
    EXPECT_EQ(load(path, w, h), rgba);
    EXPECT_EQ(w, 5);
    EXPECT_EQ(h, 3);
    EXPECT_EQ(entries(), std::vector<std::string>{"out.png"});  // no temporary left
}

// Every pixel opaque: stored as RGB (colour type 2, a quarter less to deflate), read back as
// the same RGBA, in both row orders.
TEST_F(Png, OpaqueImageIsStoredAsRgbAndReadsBackTheSame) {
    const uint32_t w = 7, h = 5;
    auto rgba = pattern(w, h);
    for (size_t p = 0; p < size_t{w} * h; ++p) rgba[p * 4 + 3] = 255;
    for (const bool bottomUp : {false, true}) {
        const fs::path path = dir_ / (bottomUp ? "opaque-up.png" : "opaque.png");
        writePng(path, w, h, rgba, bottomUp);
        const std::string bytes = readAll(path);
        ASSERT_GT(bytes.size(), 26u);
        EXPECT_EQ(bytes[25], 2) << "colour type";  // IHDR data starts at byte 16
        int lw = 0, lh = 0;
        const auto loaded = load(path, lw, lh);
        ASSERT_EQ(loaded.size(), rgba.size());
        const size_t row = w * 4;
        for (uint32_t y = 0; y < h; ++y) {
            const uint32_t source = bottomUp ? h - 1 - y : y;
            EXPECT_TRUE(std::equal(loaded.begin() + y * row, loaded.begin() + (y + 1) * row,
                                   rgba.begin() + source * row))
                << "row " << y << (bottomUp ? " (bottom-up)" : "");
        }
    }
    // One pixel not quite opaque keeps the alpha channel.
    rgba[3] = 254;
    writePng(dir_ / "alpha.png", w, h, rgba, false);
    EXPECT_EQ(readAll(dir_ / "alpha.png")[25], 6) << "colour type";
}

TEST_F(Png, BottomUpFlipsRows) {
    const uint32_t w = 4, h = 3;
    const auto rgba = pattern(w, h);
    const fs::path path = dir_ / "flipped.png";
    writePng(path, w, h, rgba, true);
    int lw = 0, lh = 0;
    const auto loaded = load(path, lw, lh);
    ASSERT_EQ(loaded.size(), rgba.size());
    const size_t row = w * 4;
    for (uint32_t y = 0; y < h; ++y) {
        EXPECT_TRUE(std::equal(loaded.begin() + y * row, loaded.begin() + (y + 1) * row,
                               rgba.begin() + (h - 1 - y) * row))
            << "row " << y;
    }
}

TEST_F(Png, ReplacesAnExistingFile) {
    const fs::path path = dir_ / "out.png";
    std::ofstream(path) << "old";
    writePng(path, 2, 2, pattern(2, 2), false);
    int w = 0, h = 0;
    EXPECT_EQ(load(path, w, h), pattern(2, 2));
}

TEST_F(Png, MissingFolderThrowsNamingThePath) {
    const fs::path path = dir_ / "missing" / "out.png";
    const std::string message = messageOf([&] { writePng(path, 2, 2, pattern(2, 2), false); });
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
    EXPECT_FALSE(fs::exists(dir_ / "missing"));
    EXPECT_TRUE(entries().empty());
}

TEST_F(Png, WrongPixelCountThrowsAndKeepsTheOldFile) {
    const fs::path path = dir_ / "keep.png";
    std::ofstream(path) << "precious";
    const std::string message = messageOf([&] { writePng(path, 4, 4, pattern(2, 2), false); });
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("got 16"), std::string::npos) << message;
    EXPECT_EQ(readAll(path), "precious");
    EXPECT_EQ(entries(), std::vector<std::string>{"keep.png"});
}

TEST_F(Png, FailedRenameKeepsTargetAndRemovesTemporary) {
    // A non-empty folder under the target name: the rename fails after the temporary file was
    // written, which must then be removed.
    const fs::path path = dir_ / "busy.png";
    fs::create_directories(path / "inside");
    const std::string message = messageOf([&] { writePng(path, 2, 2, pattern(2, 2), false); });
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_TRUE(fs::is_directory(path / "inside"));
    EXPECT_EQ(entries(), std::vector<std::string>{"busy.png"});
}

TEST_F(Png, UnwritableFolderKeepsTheOldFile) {
    if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
    const fs::path path = dir_ / "keep.png";
    std::ofstream(path) << "precious";
    fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
    const std::string message = messageOf([&] { writePng(path, 2, 2, pattern(2, 2), false); });
    fs::permissions(dir_, fs::perms::owner_all);
    EXPECT_NE(message.find("Permission denied"), std::string::npos) << message;
    EXPECT_EQ(readAll(path), "precious");
    EXPECT_EQ(entries(), std::vector<std::string>{"keep.png"});
}

TEST_F(Png, ZeroSizeThrows) {
    const std::string message =
        messageOf([&] { writePng(dir_ / "empty.png", 0, 0, std::span<const uint8_t>{}, false); });
    EXPECT_NE(message.find("empty.png"), std::string::npos) << message;
    EXPECT_TRUE(entries().empty());
}

TEST_F(Png, CheckWritable) {
    EXPECT_NO_THROW(checkWritable(dir_ / "new.png"));
    EXPECT_TRUE(entries().empty());  // the probe file is gone
    const fs::path missing = dir_ / "no" / "such" / "x.png";
    const std::string message = messageOf([&] { checkWritable(missing); });
    EXPECT_NE(message.find(missing.string()), std::string::npos) << message;
    EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
    const std::string folder = messageOf([&] { checkWritable(dir_); });
    EXPECT_NE(folder.find("is a folder"), std::string::npos) << folder;
}

TEST_F(Png, CheckWritableRelativePath) {
    // A bare file name refers to the working directory: changed in a child process only, so
    // that this one keeps its own.
    EXPECT_EXIT(
        {
            fs::current_path(dir_);
            checkWritable("relative.png");
            writePng("relative.png", 1, 1, pattern(1, 1), false);
            std::exit(0);
        },
        ::testing::ExitedWithCode(0), "");
    EXPECT_EQ(entries(), std::vector<std::string>{"relative.png"});
}

}  // namespace
}  // namespace crystals
