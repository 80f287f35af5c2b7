// resgen's output is atomic: a missing input or a failed write leaves the old output and no
// temporary; a full device fails the write.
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

TEST_F(Fixture, MissingInputLeavesOldOutputUntouched) {
    writeFile(dir / "out.res", "old contents");
    const auto r = pack({"-o", "out.res", "in/a.txt", "in/missing"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "in/missing: cannot stat")) << r.err;
    EXPECT_EQ(readFile(dir / "out.res"), restest::bytesOf("old contents"));
}

TEST_F(Fixture, FailedWriteLeavesOldOutputAndNoTemporary) {
    writeFile(dir / "out.res", "old contents");
    // A 100 KiB file size limit: the 200 KB entry makes write() fail part way.
    const auto r = run(
        {"/bin/sh", "-c", "ulimit -f 100 && exec " + resgen + " -o out.res -C in sub/b.bin a.txt"},
        dir.path());
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "write failed")) << r.err;
    EXPECT_EQ(readFile(dir / "out.res"), restest::bytesOf("old contents"));
    std::size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
        (void)e;
        ++files;
    }
    EXPECT_EQ(files, 2u);  // in/ and out.res: no temporary left
}

TEST_F(Fixture, WriteToFullDeviceFails) {
    if (!std::filesystem::exists("/dev/full")) GTEST_SKIP();
    const auto r = run({"/bin/sh", "-c", resgen + " -C in sub/b.bin > /dev/full"}, dir.path());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "standard output: write failed")) << r.err;
}

}  // namespace
