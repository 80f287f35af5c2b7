// resgen unpack into a folder someone prepared: symbolic links in the tree are not followed,
// hard and symbolic links at an entry's name are replaced, not written through, an entry that
// fails leaves the old file, and a failure says what was already unpacked.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <algorithm>

#include "res/archive.hpp"
#include "tool_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace resgentest;

std::string text(const fs::path& p) {
    const auto b = readFile(p);
    return {reinterpret_cast<const char*>(b.data()), b.size()};
}

std::vector<std::string> namesIn(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
}

// c.res holds a.txt and sub/b.bin; out/ is where it is unpacked.
struct Unpack : ::testing::Test {
    TempDir dir;
    fs::path out;
    void SetUp() override {
        out = dir / "out";
        writeFile(dir / "in/a.txt", "alpha\n");
        writeFile(dir / "in/sub/b.bin", restest::randomBytes(200'000, 3));
        fs::create_directories(out);
        const auto r = run({resgen, "-o", "c.res", "-C", "in", "a.txt", "sub/b.bin"}, dir.path());
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    restest::RunResult unpack(const std::string& archive = "c.res") {
        return run({resgen, "unpack", (dir / archive).string(), "-C", out.string()});
    }
    // A copy of c.res with one byte of `entry`'s data flipped: its checksum fails.
    void corrupt(const std::string& entry, const std::string& into) {
        auto bytes = readFile(dir / "c.res");
        const auto a = res::Archive::open(dir / "c.res");
        const std::size_t at = a.byteOffset(a.find(entry) - a.entries().data()) + 10;
        bytes[at] = ~bytes[at];
        writeFile(dir / into, bytes);
    }
};

TEST_F(Unpack, SymlinkedFolderIsNotFollowed) {
    fs::create_directories(dir / "elsewhere");
    fs::create_directory_symlink(dir / "elsewhere", out / "sub");
    auto r = unpack();
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "refusing to unpack \"sub/b.bin\"")) << r.err;
    EXPECT_TRUE(contains(r.err, (out / "sub").string() + ": a symbolic link")) << r.err;
    EXPECT_TRUE(fs::is_empty(dir / "elsewhere"));
    EXPECT_EQ(namesIn(out), std::vector<std::string>{"sub"});  // checked before writing

    // -C DIR itself may be a link (the caller chose it): followed.
    fs::remove(out / "sub");
    fs::create_directory_symlink(dir / "elsewhere", dir / "via");
    r = run({resgen, "unpack", (dir / "c.res").string(), "-C", (dir / "via").string()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(text(dir / "elsewhere/a.txt"), "alpha\n");
}

TEST_F(Unpack, LinksAtEntryNamesAreReplacedNotWrittenThrough) {
    writeFile(dir / "victim", "precious");
    writeFile(dir / "victim2", "precious too");
    fs::create_hard_link(dir / "victim", out / "a.txt");
    fs::create_directories(out / "sub");
    fs::create_symlink(dir / "victim2", out / "sub/b.bin");
    const auto r = unpack();
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(text(dir / "victim"), "precious");
    EXPECT_EQ(text(dir / "victim2"), "precious too");
    EXPECT_EQ(fs::hard_link_count(dir / "victim"), 1u);
    EXPECT_EQ(text(out / "a.txt"), "alpha\n");
    EXPECT_EQ(fs::symlink_status(out / "sub/b.bin").type(), fs::file_type::regular);
    EXPECT_EQ(readFile(out / "sub/b.bin"), readFile(dir / "in/sub/b.bin"));
}

TEST_F(Unpack, FailedEntryLeavesTheOldFileAndSaysWhatWasUnpacked) {
    corrupt("sub/b.bin", "bad.res");
    writeFile(out / "sub/b.bin", "old contents");
    const auto r = unpack("bad.res");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "checksum mismatch: the data of \"sub/b.bin\" is corrupt"))
        << r.err;
    EXPECT_TRUE(contains(
        r.err, "unpacked 1 of 2 entries under " + out.string() + " before the failure: \"a.txt\""))
        << r.err;
    EXPECT_EQ(text(out / "sub/b.bin"), "old contents");
    EXPECT_EQ(namesIn(out / "sub"), std::vector<std::string>{"b.bin"});  // no temporary left
    EXPECT_EQ(text(out / "a.txt"), "alpha\n");
}

TEST_F(Unpack, ManyUnpackedAreReportedByCountFirstAndLast) {
    std::vector<std::string> args{resgen, "-o", "many.res", "-C", "in"};
    for (int i = 0; i < 8; ++i) {
        writeFile(dir / "in/f" / std::to_string(i), std::to_string(i));
        args.push_back("f/" + std::to_string(i));
    }
    args.push_back("sub/b.bin");  // sorts last
    ASSERT_EQ(run(args, dir.path()).exitCode, 0);
    fs::copy_file(dir / "many.res", dir / "c.res", fs::copy_options::overwrite_existing);
    corrupt("sub/b.bin", "bad.res");
    const auto r = unpack("bad.res");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "unpacked 8 of 9 entries under " + out.string() +
                                    " before the failure, from \"f/0\" to \"f/7\""))
        << r.err;
    EXPECT_FALSE(fs::exists(out / "sub/b.bin"));
}

}  // namespace
