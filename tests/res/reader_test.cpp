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

void put32(std::vector<std::byte>& v, std::size_t at, std::uint32_t x) {
    v[at] = std::byte(x >> 24);
    v[at + 1] = std::byte(x >> 16);
    v[at + 2] = std::byte(x >> 8);
    v[at + 3] = std::byte(x);
}

// The message of the res::Error thrown for `bytes`, or "" if it parses.
std::string errorOf(const std::vector<std::byte>& bytes) {
    try {
        res::Archive::view(bytes, "bad.res");
    } catch (const res::Error& e) {
        return e.what();
    }
    return "";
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

struct Malformed {
    const char* what;
    std::vector<std::byte> bytes;
    std::vector<std::string> expect;  // all must appear in the message
};

std::vector<Malformed> malformedCases() {
    std::vector<Malformed> cases;
    auto g = golden2014();
    {
        auto b = g;
        b[2] = std::byte{'X'};
        cases.push_back({"bad magic", b, {"bad.res", "header, byte 0", "bad magic", "52 45 58"}});
    }
    {
        auto b = g;
        b[3] = std::byte{2};
        cases.push_back({"bad version", b, {"header, byte 3", "version 2", "expected 1"}});
    }
    cases.push_back({"truncated header",
                     std::vector<std::byte>(g.begin(), g.begin() + 7),
                     {"header, byte 0", "truncated header", "got 7"}});
    cases.push_back({"empty", {}, {"truncated header", "got 0"}});
    {
        auto b = g;
        put32(b, 4, 5);  // 69 bytes hold at most (69 - 8) / 13 = 4 entries
        cases.push_back({"count", b, {"header, byte 4", "entry count 5", "at most 4"}});
        put32(b, 4, 0xFFFF'FFFF);
        cases.push_back({"huge count", b, {"header, byte 4", "entry count 4294967295"}});
    }
    {
        auto b = g;
        put32(b, 21, 1000);
        cases.push_back(
            {"name length", b, {"entry 1, byte 21", "name length 1000", "past the end"}});
        put32(b, 21, 0xFFFF'FFFF);
        cases.push_back({"name length max", b, {"entry 1, byte 21", "name length 4294967295"}});
    }
    {
        // count 2: entry 0 takes 22 bytes, entry 1 has its name but not its size and offset.
        auto b = restest::hexBytes({0x52, 0x45, 0x53, 0x01, 0,   0,   0,   2,  //
                                    0,    0,    0,    10,   'a', 'b', 'c', 'd', 'e', 'f', 'g',
                                    'h',  'i',  'j',  0,    0,   0,   0,   0,   0,   0,   30,  //
                                    0,    0,    0,    1,    'k', 0});
        cases.push_back(
            {"truncated fields", b, {"entry 1, byte 35", "truncated entry table", "1 left"}});
    }
    {
        // count 2: entry 0 takes 24 bytes, then only 2 bytes of entry 1's name length.
        auto b =
            restest::hexBytes({0x52, 0x45, 0x53, 0x01, 0,   0,   0,   2,  //
                               0,    0,    0,    12,   'a', 'b', 'c', 'd', 'e', 'f', 'g', 'h',
                               'i',  'j',  'k',  'l',  0,   0,   0,   0,   0,   0,   0,   32,  //
                               0,    0});
        cases.push_back({"truncated name length", b, {"entry 1, byte 32", "2 left"}});
    }
    {
        auto b = g;
        put32(b, 41, 100);  // z's size
        cases.push_back(
            {"size past end", b, {"entry 2, byte 41", "size 100", "past the end", "69 bytes"}});
    }
    {
        auto b = g;
        put32(b, 45, 60);  // z's offset
        put32(b, 41, 10);
        cases.push_back({"offset past end", b, {"entry 2, byte 41", "offset 60 size 10"}});
    }
    {
        auto b = g;
        put32(b, 13, 0x20);
        put32(b, 17, 0xFFFF'FFF0);
        cases.push_back({"overflow", b, {"entry 0, byte 13", "overflows 32 bits"}});
    }
    {
        auto b = g;
        put32(b, 32, 40);  // b/c's offset inside the table (which ends at 49)
        cases.push_back(
            {"overlap", b, {"entry 1, byte 32", "overlaps the entry table", "ends at byte 49"}});
    }
    {
        auto b = g;
        put32(b, 8, 0);
        cases.push_back({"empty name", b, {"entry 0, byte 8", "empty name"}});
    }
    {
        auto b = g;
        b[26] = std::byte{0};  // "b\0c"
        cases.push_back({"NUL in name", b, {"entry 1, byte 26", "NUL"}});
    }
    {
        auto b = g;
        b[40] = std::byte{'a'};  // z renamed a
        cases.push_back(
            {"duplicate", b, {"entry 2, byte 36", "duplicate name \"a\"", "also entry 0"}});
    }
    return cases;
}

TEST(Reader, EveryMalformedCaseNamesArchiveEntryAndOffset) {
    for (const Malformed& c : malformedCases()) {
        // An exactly-sized heap copy, so that AddressSanitizer sees any read past the end.
        const std::vector<std::byte> bytes = c.bytes;
        const std::string message = errorOf(bytes);
        ASSERT_FALSE(message.empty()) << c.what << ": accepted";
        for (const std::string& part : c.expect)
            EXPECT_NE(message.find(part), std::string::npos)
                << c.what << ": \"" << message << "\" lacks \"" << part << "\"";
    }
}

TEST(Reader, NoPrefixOrSingleByteChangeReadsOutOfBounds) {
    const auto g = golden2014();
    for (std::size_t n = 0; n <= g.size(); ++n) {
        const std::vector<std::byte> prefix(g.begin(), g.begin() + static_cast<long>(n));
        const std::string m = errorOf(prefix);
        if (n < 69) {
            EXPECT_FALSE(m.empty()) << n;
        }
    }
    for (std::size_t i = 0; i < g.size(); ++i)
        for (unsigned v : {0x00u, 0x01u, 0x7Fu, 0x80u, 0xFFu}) {
            auto b = g;
            b[i] = std::byte(v);
            (void)errorOf(b);  // either outcome; never a crash or an out-of-bounds read
        }
}

}  // namespace
