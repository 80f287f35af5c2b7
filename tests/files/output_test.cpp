// files::Output on files: a new path and a regular file are written under a temporary name and
// renamed on commit(); a symbolic link is kept and its target replaced; a link to nothing and
// a folder are refused. An output not committed, or whose write failed, leaves the old file
// and no temporary.
#include <sys/resource.h>
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <string>

#include "files/error.hpp"
#include "files/output.hpp"
#include "support.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace filestest;
using Names = std::vector<std::string>;
using Kind = files::Destination::Kind;

ino_t inode(const fs::path& p) {
    struct stat st {};
    EXPECT_EQ(::lstat(p.c_str(), &st), 0) << p;
    return st.st_ino;
}

struct FileOutput : testing::Test {
    crystals::test::TempDir dir;
};

TEST_F(FileOutput, NewPathIsCreatedOnCommitOnly) {
    const fs::path path = dir / "new.txt";
    files::Output out(path);
    EXPECT_EQ(out.kind(), Kind::replaced);
    out.write(bytes("hello"));
    EXPECT_FALSE(fs::exists(path)) << "visible before commit";
    ASSERT_EQ(namesIn(dir.path()).size(), 1u);
    EXPECT_EQ(out.temporary().parent_path(), dir.path()) << "the temporary is beside it";
    out.commit();
    EXPECT_EQ(readAll(path), "hello");
    EXPECT_EQ(namesIn(dir.path()), Names{"new.txt"});
}

TEST_F(FileOutput, NewFileHasTheUsualPermissions) {
    const mode_t mask = ::umask(022);
    files::Output out(dir / "p");
    out.commit();
    ::umask(mask);
    EXPECT_EQ(fs::status(dir / "p").permissions(), fs::perms::owner_read | fs::perms::owner_write |
                                                       fs::perms::group_read |
                                                       fs::perms::others_read);
}

TEST_F(FileOutput, RegularFileIsReplacedByARename) {
    const fs::path path = dir / "old.txt";
    writeAll(path, "old contents");
    const ino_t before = inode(path);
    files::Output out(path);
    out.write(bytes("new"));
    EXPECT_EQ(readAll(path), "old contents") << "written in place";
    out.commit();
    EXPECT_EQ(readAll(path), "new");
    EXPECT_NE(inode(path), before) << "not renamed over";
    EXPECT_EQ(namesIn(dir.path()), Names{"old.txt"});
}

TEST_F(FileOutput, UncommittedOutputLeavesTheOldFileAndNoTemporary) {
    const fs::path path = dir / "keep.txt";
    writeAll(path, "precious");
    {
        files::Output out(path);
        out.write(bytes("half a fi"));
    }
    EXPECT_EQ(readAll(path), "precious");
    EXPECT_EQ(namesIn(dir.path()), Names{"keep.txt"});
    { files::Output fresh(dir / "never.txt"); }
    EXPECT_EQ(namesIn(dir.path()), Names{"keep.txt"});
}

TEST_F(FileOutput, LinkIsKeptAndItsTargetReplaced) {
    fs::create_directory(dir / "real");
    writeAll(dir / "real/target.txt", "old");
    fs::create_symlink("real/target.txt", dir / "link.txt");
    files::Output out(dir / "link.txt");
    EXPECT_EQ(out.label(), (dir / "link.txt").string());
    EXPECT_EQ(out.temporary().parent_path(), fs::canonical(dir / "real"))
        << "the temporary is beside the target, on its file system";
    out.write(bytes("new"));
    out.commit();
    EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
    EXPECT_EQ(fs::read_symlink(dir / "link.txt"), "real/target.txt");
    EXPECT_EQ(readAll(dir / "real/target.txt"), "new");
    EXPECT_EQ(namesIn(dir.path()), (Names{"link.txt", "real"}));
    EXPECT_EQ(namesIn(dir / "real"), Names{"target.txt"});
}

TEST_F(FileOutput, ChainOfLinksReplacesTheLastTarget) {
    writeAll(dir / "target.txt", "old");
    fs::create_symlink("target.txt", dir / "one");
    fs::create_symlink("one", dir / "two");
    files::Output out(dir / "two");
    out.write(bytes("new"));
    out.commit();
    EXPECT_TRUE(fs::is_symlink(dir / "one"));
    EXPECT_TRUE(fs::is_symlink(dir / "two"));
    EXPECT_EQ(readAll(dir / "target.txt"), "new");
}

TEST_F(FileOutput, DanglingLinkIsRefusedAndNothingIsCreated) {
    fs::create_symlink("missing.txt", dir / "dangling");
    const std::string message = failure([&] { files::Output out(dir / "dangling"); });
    EXPECT_NE(message.find((dir / "dangling").string() + ": a symbolic link to a missing file"),
              std::string::npos)
        << message;
    EXPECT_TRUE(fs::is_symlink(dir / "dangling"));
    EXPECT_EQ(namesIn(dir.path()), Names{"dangling"});
}

TEST_F(FileOutput, FolderIsRefused) {
    fs::create_directory(dir / "sub");
    try {
        files::Output out(dir / "sub");
        ADD_FAILURE() << "a folder was opened as an output";
    } catch (const files::Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  (dir / "sub").string() + ": a folder: expected a file name");
        EXPECT_EQ(e.cause(), "it is a folder");
    }
    EXPECT_TRUE(fs::is_directory(dir / "sub"));
}

TEST_F(FileOutput, MissingFolderNamesTheFileAndTheCause) {
    try {
        files::Output out(dir / "no/such.txt");
        ADD_FAILURE() << "opened in a missing folder";
    } catch (const files::Error& e) {
        EXPECT_NE(std::string(e.what()).find((dir / "no/such.txt").string() +
                                             ": cannot create a temporary file in " +
                                             (dir / "no").string()),
                  std::string::npos)
            << e.what();
        EXPECT_EQ(e.cause(), "No such file or directory");
    }
}

// A file size limit makes the write fail half-way (SIGXFSZ ignored: write() returns EFBIG):
// the old file stays, no temporary is left, and the error names the file.
TEST_F(FileOutput, FailedWriteLeavesNothingUnderTheFinalName) {
    const fs::path path = dir / "big.bin";
    writeAll(path, "old");
    const std::string big(1 << 20, 'x');
    const int status = filestest::inChild([&] {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{4096, 4096};
        if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) return 3;
        files::Output out(path);
        try {
            out.write(bytes(big));
        } catch (const files::Error& e) {
            const std::string want = path.string() + ": write failed: File too large";
            return std::string(e.what()) == want ? 0 : 4;
        }
        out.commit();  // must not be reached
        return 5;
    });
    EXPECT_EQ(status, 0) << "3: setrlimit, 4: another message, 5: the write did not fail";
    EXPECT_EQ(readAll(path), "old");
    EXPECT_EQ(namesIn(dir.path()), Names{"big.bin"});
}

}  // namespace
