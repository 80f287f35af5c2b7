// files::readRegularFile: regular files only, up to a limit, never blocking on a FIFO.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "files/error.hpp"
#include "files/read.hpp"
#include "support.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using filestest::failure;

TEST(ReadRegularFile, ReadsTheWholeFile) {
    crystals::test::TempDir dir;
    filestest::writeAll(dir / "a", "abc");
    const auto got = files::readRegularFile(dir / "a", 3);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(got.data()), got.size()), "abc");
}

TEST(ReadRegularFile, RefusesBeyondTheLimit) {
    crystals::test::TempDir dir;
    filestest::writeAll(dir / "a", "abcd");
    EXPECT_EQ(failure([&] { files::readRegularFile(dir / "a", 3); }),
              (dir / "a").string() + ": 4 bytes, beyond the limit of 3 bytes");
}

TEST(ReadRegularFile, RefusesWhatIsNotARegularFile) {
    crystals::test::TempDir dir;
    ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0) << std::strerror(errno);
    EXPECT_EQ(failure([&] { files::readRegularFile(dir / "fifo", 100); }),
              (dir / "fifo").string() + ": not a regular file (a FIFO); expected a regular file");
    EXPECT_EQ(failure([&] { files::readRegularFile("/dev/zero", 100); }),
              "/dev/zero: not a regular file (a character device); expected a regular file");
    EXPECT_EQ(failure([&] { files::readRegularFile(dir / "missing", 100); }),
              (dir / "missing").string() + ": cannot open: No such file or directory");
}

}  // namespace
