// The resgen tool, run as a separate process: packing, -C, merging, list, extract, resread and
// unpack. Its refusals, usage, verify and atomic output are in inputs_test, usage_test,
// verify_test and atomic_output_test.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <array>
#include <cstring>
#include <string>
#include <vector>

#include "golden.hpp"
#include "res/archive.hpp"
#include "source_tree.hpp"
#include "tool_support.hpp"

namespace {

using namespace resgentest;

// The names of `a`'s entries, in table order.
std::vector<std::string> entryNames(const res::Archive& a) {
    std::vector<std::string> names;
    for (const res::EntryView& e : a.entries()) names.emplace_back(e.name);
    return names;
}

TEST_F(Fixture, PacksToStdoutAndOutTheSame) {
    // The 2014 usage: resgen FILE... > out.res
    const auto r = run({"/bin/sh", "-c", resgen + " in/a.txt in/sub/b.bin > std.res"}, dir.path());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_EQ(pack({"-o", "o.res", "in/a.txt", "in/sub/b.bin"}).exitCode, 0);
    EXPECT_EQ(readFile(dir / "std.res"), readFile(dir / "o.res"));
    const auto a = res::Archive::open(dir / "o.res");
    ASSERT_EQ(a.entries().size(), 2u);
    EXPECT_EQ(a.entries()[0].name, "in/a.txt");  // named by the argument
}

TEST_F(Fixture, DashCNamesRelativeToTheFolder) {
    const auto r = pack({"-o", "c.res", "-C", "in", "a.txt", "sub/b.bin", "empty"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto a = res::Archive::open(dir / "c.res");
    ASSERT_EQ(entryNames(a), (std::vector<std::string>{"a.txt", "empty", "sub/b.bin"}));
    const auto b = readFile(dir / "in/sub/b.bin");
    EXPECT_TRUE(std::equal(b.begin(), b.end(), a.find("sub/b.bin")->data.begin(),
                           a.find("sub/b.bin")->data.end()));
    // -C applies to the FILEs after it only; an absolute FILE after -C is a usage error.
    EXPECT_EQ(pack({"-o", "d.res", "in/a.txt", "-C", "in/sub", "b.bin"}).exitCode, 0);
    const auto d = res::Archive::open(dir / "d.res");
    EXPECT_NE(d.find("in/a.txt"), nullptr);
    EXPECT_NE(d.find("b.bin"), nullptr);
    const auto abs = pack({"-o", "e.res", "-C", "in", (dir / "in/a.txt").string()});
    EXPECT_EQ(abs.exitCode, 2);
    EXPECT_TRUE(contains(abs.err, "absolute")) << abs.err;
}

TEST_F(Fixture, Deterministic) {
    ASSERT_EQ(pack({"-o", "1.res", "-C", "in", "a.txt", "sub/b.bin"}).exitCode, 0);
    std::filesystem::last_write_time(
        dir / "in/a.txt", std::filesystem::file_time_type::clock::now() - std::chrono::hours(100));
    ASSERT_EQ(pack({"-o", "2.res", "-C", "in", "sub/b.bin", "a.txt"}).exitCode, 0);
    EXPECT_EQ(readFile(dir / "1.res"), readFile(dir / "2.res"));
}

TEST_F(Fixture, MergesArchivesAndRefusesDuplicates) {
    writeFile(dir / "old.res", restest::golden2014());
    ASSERT_EQ(pack({"-o", "part.res", "-C", "in", "a.txt"}).exitCode, 0);
    const auto r = pack({"-o", "m.res", "old.res", "part.res", "-C", "in", "empty"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto a = res::Archive::open(dir / "m.res");
    ASSERT_EQ(a.entries().size(), 5u);  // a, a.txt, b/c, empty, z
    EXPECT_NE(a.find("b/c"), nullptr);
    EXPECT_NE(a.find("a.txt"), nullptr);

    const auto dup = pack({"-o", "m.res", "part.res", "-C", "in", "a.txt"});
    EXPECT_EQ(dup.exitCode, 1);
    EXPECT_TRUE(contains(dup.err, "duplicate entry name \"a.txt\"")) << dup.err;
    EXPECT_TRUE(contains(dup.err, "part.res (entry 1)")) << dup.err;
    EXPECT_TRUE(contains(dup.err, "in/a.txt")) << dup.err;
    EXPECT_EQ(pack({"--replace", "-o", "r.res", "part.res", "-C", "in", "a.txt"}).exitCode, 0);
}

TEST_F(Fixture, ListShowsUserEntries) {
    ASSERT_EQ(pack({"-o", "c.res", "-C", "in", "a.txt", "empty"}).exitCode, 0);
    const auto r = run({resgen, "list", (dir / "c.res").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, "a.txt\t6\t80\nempty\t0\t96\n");  // no .res-checksums line
    writeFile(dir / "old.res", restest::golden2014());
    EXPECT_EQ(run({resgen, "list", (dir / "old.res").string()}).out,
              "a\t2\t64\nb/c\t0\t66\nz\t3\t66\n");
}

TEST_F(Fixture, ExtractAndResread) {
    ASSERT_EQ(pack({"-o", "c.res", "-C", "in", "a.txt", "sub/b.bin"}).exitCode, 0);
    const std::string archive = (dir / "c.res").string();
    auto r = run({resgen, "extract", archive, "a.txt"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.out, "alpha\n");
    r = run({resgen, "extract", archive, "sub/b.bin", "-o", (dir / "b.out").string()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readFile(dir / "b.out"), readFile(dir / "in/sub/b.bin"));
    r = run({resread, archive, "a.txt"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, "alpha\n");
    r = run({resgen, "extract", archive, "nope"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "no entry named \"nope\"")) << r.err;
    EXPECT_EQ(run({resread, archive}).exitCode, 2);
}

TEST_F(Fixture, UnpackWritesEveryEntry) {
    ASSERT_EQ(pack({"-o", "c.res", "-C", "in", "a.txt", "sub/b.bin", "empty"}).exitCode, 0);
    const auto r = run({resgen, "unpack", (dir / "c.res").string(), "-C", (dir / "out").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* f : {"a.txt", "sub/b.bin", "empty"})
        EXPECT_EQ(readFile(dir / "out" / f), readFile(dir / "in" / f)) << f;
}

TEST_F(Fixture, LeadingDotSlashIsNotPartOfTheName) {
    // What `resgen -C in $(cd in && find . -type f)` passes.
    const auto r = pack({"-o", "dot.res", "-C", "in", "./a.txt", "./sub/b.bin", ".//empty"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto a = res::Archive::open(dir / "dot.res");
    ASSERT_EQ(entryNames(a), (std::vector<std::string>{"a.txt", "empty", "sub/b.bin"}));
    ASSERT_EQ(pack({"-o", "plain.res", "-C", "in", "a.txt", "sub/b.bin", "empty"}).exitCode, 0);
    EXPECT_EQ(readFile(dir / "dot.res"), readFile(dir / "plain.res"));
    EXPECT_EQ(pack({"-o", "none.res", "./"}).exitCode, 2);
}

}  // namespace
