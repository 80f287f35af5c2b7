// res::Archive on malformed bytes: every case names the archive, the entry index and the byte
// offset in its message, and no prefix or single-byte change of an archive reads out of bounds.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "golden.hpp"
#include "res/archive.hpp"
#include "support.hpp"
#include "written_archives.hpp"

namespace {

using restest::golden2014;
using restest::put32;

// The message of the res::Error thrown for `bytes`, or "" if it parses.
std::string errorOf(const std::vector<std::byte>& bytes) {
    try {
        res::Archive::view(bytes, "bad.res");
    } catch (const res::Error& e) {
        return e.what();
    }
    return "";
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
