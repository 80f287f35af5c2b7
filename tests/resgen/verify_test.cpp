// resgen verify and malformed archives: the checksums reported, exit 1 with the details.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <array>
#include <cstring>

#include "golden.hpp"
#include "res/archive.hpp"
#include "source_tree.hpp"
#include "tool_support.hpp"

namespace {

using namespace resgentest;

TEST_F(Fixture, VerifyReportsChecksums) {
    ASSERT_EQ(pack({"-o", "c.res", "-C", "in", "a.txt", "sub/b.bin"}).exitCode, 0);
    auto r = run({resgen, "verify", (dir / "c.res").string()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "2 entries, structure and CRC-32C checksums OK")) << r.out;
    auto bytes = readFile(dir / "c.res");
    const auto a = res::Archive::open(dir / "c.res");
    const std::size_t at = a.byteOffset(1) + 1000;
    bytes[at] = ~bytes[at];
    writeFile(dir / "bad.res", bytes);
    r = run({resgen, "verify", (dir / "bad.res").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "bad.res: entry 2 \"sub/b.bin\"")) << r.err;
    EXPECT_TRUE(contains(r.err, "checksum mismatch")) << r.err;
    // extract checks the entry's checksum too, and leaves no output file behind.
    r = run({resgen, "extract", (dir / "bad.res").string(), "sub/b.bin", "-o",
             (dir / "b.out").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_FALSE(std::filesystem::exists(dir / "b.out"));
    writeFile(dir / "old.res", restest::golden2014());
    r = run({resgen, "verify", (dir / "old.res").string()});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_TRUE(contains(r.out, "no checksums")) << r.out;
}

TEST_F(Fixture, MalformedArchivesExitOneWithDetails) {
    auto b = restest::golden2014();
    b[44] = std::byte{0x7F};  // z's size
    writeFile(dir / "bad.res", b);
    const std::string archive = (dir / "bad.res").string();
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{resgen, "list", archive},
          {resgen, "verify", archive},
          {resgen, "extract", archive, "a"},
          {resread, archive, "a"},
          {resgen, "unpack", archive, "-C", (dir / "o").string()}}) {
        const auto r = run(args);
        EXPECT_EQ(r.exitCode, 1) << args[1];
        EXPECT_TRUE(contains(r.err, "bad.res: entry 2, byte 41: data offset 66 size 127")) << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "o"));
    const auto m = pack({"-o", "x.res", "bad.res"});  // a malformed RES input
    EXPECT_EQ(m.exitCode, 1);
    EXPECT_TRUE(contains(m.err, "entry 2, byte 41")) << m.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.res"));
}

}  // namespace
