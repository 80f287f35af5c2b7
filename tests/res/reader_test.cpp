// res::Archive: 2014 archives, lookups, views, and every malformed case with the archive,
// entry index and byte offset in the message.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "golden.hpp"
#include "res/archive.hpp"
#include "res/crc32c.hpp"
#include "res/mapped_file.hpp"
#include "support.hpp"

namespace {

using restest::golden2014;

std::string text(std::span<const std::byte> b) {
    return {reinterpret_cast<const char*>(b.data()), b.size()};
}

TEST(Reader, Reads2014Archive) {
    const auto bytes = golden2014();
    const auto a = res::Archive::view(bytes, "old.res");
    ASSERT_EQ(a.entries().size(), 3u);
    EXPECT_FALSE(a.hasChecksums());
    EXPECT_EQ(a.entries()[0].name, "a");
    EXPECT_EQ(text(a.entries()[0].data), "hi");
    EXPECT_EQ(a.entries()[1].name, "b/c");
    EXPECT_TRUE(a.entries()[1].data.empty());
    EXPECT_EQ(text(a.entries()[2].data), "xyz");
    EXPECT_EQ(a.byteOffset(2), 66u);
    EXPECT_NO_THROW(a.verify());  // nothing to check: no checksums
}

TEST(Reader, FindReturnsViewsIntoTheBytes) {
    const auto bytes = golden2014();
    const auto a = res::Archive::view(bytes, "old.res");
    const res::EntryView* z = a.find("z");
    ASSERT_NE(z, nullptr);
    EXPECT_EQ(z->data.data(), bytes.data() + 66);  // a view, not a copy
    EXPECT_EQ(a.find("b/c"), &a.entries()[1]);
    EXPECT_EQ(a.find("b"), nullptr);
    EXPECT_EQ(a.find(""), nullptr);
    EXPECT_EQ(a.find("zz"), nullptr);
    EXPECT_EQ(a.label(), "old.res");
}

TEST(Reader, UnsortedTableStillFound) {  // readers follow the table, any order is legal
    auto bytes =
        restest::hexBytes({0x52, 0x45, 0x53, 0x01, 0,   0, 0, 2,                  //
                           0,    0,    0,    1,    'z', 0, 0, 0, 1, 0, 0, 0, 34,  //
                           0,    0,    0,    1,    'a', 0, 0, 0, 1, 0, 0, 0, 35, 'Z', 'A'});
    const auto a = res::Archive::view(bytes, "u.res");
    ASSERT_NE(a.find("a"), nullptr);
    EXPECT_EQ(text(a.find("a")->data), "A");
    EXPECT_EQ(text(a.find("z")->data), "Z");
}

TEST(Reader, EmptyArchiveOf8Bytes) {
    const auto bytes = restest::hexBytes({0x52, 0x45, 0x53, 0x01, 0, 0, 0, 0});
    EXPECT_TRUE(res::Archive::view(bytes, "e.res").entries().empty());
}

TEST(Reader, OpenMapsTheFileAndMoves) {
    restest::TempDir dir;
    restest::writeFile(dir / "old.res", golden2014());
    auto a = res::Archive::open(dir / "old.res");
    const auto* before = a.find("z")->data.data();
    res::Archive b = std::move(a);
    EXPECT_EQ(b.find("z")->data.data(), before);  // views survive the move
    EXPECT_EQ(text(b.find("z")->data), "xyz");
    EXPECT_EQ(b.label(), (dir / "old.res").string());
}

TEST(Reader, OpenErrorsNameTheFile) {
    restest::TempDir dir;
    try {
        res::Archive::open(dir / "missing.res");
        FAIL();
    } catch (const res::Error& e) {
        EXPECT_NE(std::string(e.what()).find("missing.res: cannot open"), std::string::npos);
    }
    restest::writeFile(dir / "empty.res", std::string_view{});
    EXPECT_THROW(res::Archive::open(dir / "empty.res"), res::Error);
    EXPECT_THROW(res::Archive::open(dir.path()), res::Error);  // a folder
}

// A FIFO with no writer, a device or a folder is refused at once, naming its kind (opening a
// FIFO used to wait forever for a writer).
TEST(Reader, WhatIsNotARegularFileIsRefusedWithoutBlocking) {
    restest::TempDir dir;
    ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
    const auto errorOpening = [](const std::filesystem::path& p, bool copy) -> std::string {
        try {
            copy ? res::Archive::read(p, 1 << 20) : res::Archive::open(p);
        } catch (const res::Error& e) {
            return e.what();
        }
        return "";
    };
    for (const bool copy : {false, true}) {
        EXPECT_EQ(
            errorOpening(dir / "fifo", copy),
            (dir / "fifo").string() + ": not a regular file (a FIFO); expected a regular file");
        EXPECT_EQ(errorOpening("/dev/zero", copy),
                  "/dev/zero: not a regular file (a character device); expected a regular file");
        EXPECT_EQ(
            errorOpening(dir.path(), copy),
            dir.path().string() + ": not a regular file (a directory); expected a regular file");
    }
}

TEST(Reader, ReadRefusesAFileBeyondItsLimit) {
    restest::TempDir dir;
    restest::writeFile(dir / "old.res", golden2014());
    const std::uint64_t size = std::filesystem::file_size(dir / "old.res");
    EXPECT_NO_THROW(res::Archive::read(dir / "old.res", size));
    try {
        res::Archive::read(dir / "old.res", size - 1);
        FAIL();
    } catch (const res::Error& e) {
        EXPECT_EQ(std::string(e.what()), (dir / "old.res").string() + ": " + std::to_string(size) +
                                             " bytes, beyond the limit of " +
                                             std::to_string(size - 1) + " bytes");
    }
}

// A mapped archive faults (SIGBUS) when its file is truncated underneath; one read() copied
// keeps its entries.
TEST(Reader, ReadArchiveSurvivesItsFileTruncated) {
    restest::TempDir dir;
    restest::writeFile(dir / "old.res", golden2014());
    const res::Archive copied = res::Archive::read(dir / "old.res", 1 << 20);
    const res::Archive mapped = res::Archive::open(dir / "old.res");
    std::filesystem::resize_file(dir / "old.res", 0);
    EXPECT_EQ(text(copied.find("z")->data), "xyz");
    EXPECT_EQ(copied.label(), (dir / "old.res").string());
    // Dies by SIGBUS (ASan reports it and exits non-zero instead).
    EXPECT_DEATH(static_cast<void>(text(mapped.find("z")->data)), "");
}

// openTable() keeps the table in memory and reads the data through the descriptor: its file
// truncated underneath, the names stay and the data is a read error (where a mapping faults).
TEST(Reader, TableOpenedArchiveSurvivesItsFileTruncated) {
    restest::TempDir dir;
    restest::writeFile(dir / "old.res", golden2014());
    const res::Archive a = res::Archive::openTable(dir / "old.res");
    ASSERT_EQ(a.entries().size(), 3u);
    EXPECT_EQ(a.dataSize(2), 3u);
    EXPECT_EQ(a.byteOffset(2), 66u);
    EXPECT_EQ(a.fileSize(), golden2014().size());
    EXPECT_TRUE(a.find("z")->data.empty());  // not in memory
    std::filesystem::resize_file(dir / "old.res", 10);
    EXPECT_EQ(a.find("z")->name, "z");
    std::string got(3, '\0');
    EXPECT_EQ(::pread(a.fd(), got.data(), 3, a.byteOffset(2)), 0);  // past the end: no data
}

TEST(Reader, MappedEmptyFile) {
    restest::TempDir dir;
    restest::writeFile(dir / "e", std::string_view{});
    res::MappedFile m(dir / "e");
    EXPECT_TRUE(m.bytes().empty());
}

}  // namespace
