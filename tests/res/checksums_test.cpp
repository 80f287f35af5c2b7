// res::Writer's checksums: corrupt data, a corrupt table and a malformed record detected; a
// corrupt merge input fails the write; mapped and table-opened archives verified through their
// descriptors.
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "res/archive.hpp"
#include "res/crc32c.hpp"
#include "res/writer.hpp"
#include "support.hpp"
#include "written_archives.hpp"

namespace {

using namespace restest;

TEST(Checksums, DetectCorruptData) {
    TempDir dir;
    auto bytes = writeToFile(threeEntries({}), dir / "x.res");
    bytes[97] = std::byte{'Y'};  // "xyz" -> "xYz", entry 3 in the table
    EXPECT_NO_THROW(res::Archive::view(bytes, "x.res", res::Archive::Check::structure));
    const auto a = res::Archive::view(bytes, "x.res", res::Archive::Check::structure);
    try {
        a.verify();
        FAIL();
    } catch (const res::Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("x.res: entry 3 \"z\", byte 96: checksum mismatch"), std::string::npos)
            << m;
    }
    EXPECT_THROW(res::Archive::view(bytes, "x.res"), res::Error);  // open checks by default
}

TEST(Checksums, DetectCorruptTable) {
    TempDir dir;
    auto bytes = writeToFile(threeEntries({}), dir / "x.res");
    bytes[66] = std::byte{'y'};  // the name "z" -> "y": still a valid table
    try {
        res::Archive::view(bytes, "x.res", res::Archive::Check::structure);
        FAIL();
    } catch (const res::Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("entry 0, byte 120"), std::string::npos) << m;
        EXPECT_NE(m.find("entry table checksum mismatch"), std::string::npos) << m;
    }
}

TEST(Checksums, RejectMalformedRecord) {
    TempDir dir;
    const auto good = writeToFile(threeEntries({}), dir / "x.res");
    auto b = good;
    b[112] = std::byte{'X'};
    EXPECT_THROW(res::Archive::view(b, "x.res", res::Archive::Check::structure), res::Error);
    b = good;
    put32(b, 116, 2);  // covers 2 entries, the archive has 3
    try {
        res::Archive::view(b, "x.res", res::Archive::Check::structure);
        FAIL();
    } catch (const res::Error& e) {
        EXPECT_NE(std::string(e.what()).find("entry 0, byte 116"), std::string::npos);
    }
    b = good;
    put32(b, 26, 8);  // record size 8 < 12
    EXPECT_THROW(res::Archive::view(b, "x.res", res::Archive::Check::structure), res::Error);
}

TEST(Checksums, CorruptMergeInputFailsTheWrite) {
    TempDir dir;
    auto bytes = writeToFile(threeEntries({}), dir / "x.res");
    bytes[80] = std::byte{'H'};
    restest::writeFile(dir / "bad.res", bytes);
    res::Writer w;
    w.addInput("bad.res", dir / "bad.res");  // only the table is read here
    const int fd = ::open((dir / "out").c_str(), O_WRONLY | O_CREAT, 0644);
    EXPECT_THROW(w.write(fd, "out"), res::Error);
    ::close(fd);
}

TEST(Checksums, VerifyOfAMappedFileReadsThroughTheDescriptor) {
    TempDir dir;
    const auto big = restest::randomBytes(9 * 1024 * 1024 + 3, 11);  // several 4 MiB chunks
    res::Writer w;
    w.addBytes("big", big, "big");
    auto bytes = writeToFile(w, dir / "x.res");
    const auto good = res::Archive::open(dir / "x.res", res::Archive::Check::structure);
    EXPECT_GE(good.fd(), 0);
    EXPECT_NO_THROW(good.verify());
    bytes[bytes.size() / 2] ^= std::byte{0x10};
    restest::writeFile(dir / "bad.res", bytes);
    const auto bad = res::Archive::open(dir / "bad.res", res::Archive::Check::structure);
    EXPECT_THROW(bad.verify(), res::Error);
    EXPECT_EQ(res::Archive::view(bytes, "v", res::Archive::Check::structure).fd(), -1);
}

// openTable(): the table in memory, the data checked through the descriptor; a corrupt entry is
// a checksum mismatch, a file truncated underneath a read error.
TEST(Checksums, TableOpenedArchiveVerifiesThroughTheDescriptor) {
    TempDir dir;
    const auto big = restest::randomBytes(5 * 1024 * 1024, 12), small = bytesOf("small");
    res::Writer w;
    w.addBytes("small", small, "small");
    w.addBytes("big", big, "big");
    auto bytes = writeToFile(w, dir / "x.res");
    EXPECT_NO_THROW(res::Archive::openTable(dir / "x.res"));  // Check::full
    const auto a =
        res::Archive::openTable(dir / "x.res", res::maxTableBytes, res::Archive::Check::structure);
    ASSERT_EQ(a.entries().size(), 2u);
    const std::size_t bigIndex = a.find("big") - a.entries().data();
    EXPECT_EQ(a.dataSize(bigIndex), big.size());
    bytes[a.byteOffset(bigIndex) + 7] ^= std::byte{0x01};
    restest::writeFile(dir / "bad.res", bytes);
    try {
        res::Archive::openTable(dir / "bad.res");
        FAIL() << "a corrupt entry passed";
    } catch (const res::Error& e) {
        EXPECT_NE(
            std::string(e.what()).find("\"big\", byte " + std::to_string(a.byteOffset(bigIndex)) +
                                       ": checksum mismatch"),
            std::string::npos)
            << e.what();
    }
    std::filesystem::resize_file(dir / "x.res", a.byteOffset(bigIndex) + 100);
    try {
        a.verify();
        FAIL() << "verify() read past the end of a truncated file";
    } catch (const res::Error& e) {
        EXPECT_NE(
            std::string(e.what()).find("x.res: entry " + std::to_string(a.tableIndex(bigIndex)) +
                                       ", byte " + std::to_string(a.byteOffset(bigIndex) + 100) +
                                       ": file ended (did it change while read?)"),
            std::string::npos)
            << e.what();
    }
}

}  // namespace
