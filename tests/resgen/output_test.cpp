// Where -o writes: a new path or a regular file is replaced atomically; "-" is standard output;
// anything else that exists (a FIFO, a device, /proc/self/fd/N) is written in place, never
// replaced; a symbolic link is kept and its target replaced (the files layer's one policy).
#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>

#include "files/output.hpp"
#include "res/archive.hpp"
#include "tool_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace resgentest;

std::string text(const std::vector<std::byte>& b) {
    return {reinterpret_cast<const char*>(b.data()), b.size()};
}

fs::file_type kind(const fs::path& p) {
    return fs::symlink_status(p).type();
}

std::size_t entriesIn(const fs::path& dir) {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        (void)e;
        ++n;
    }
    return n;
}

// in/a.txt and ref.res, the archive packed from it into a regular file.
struct Output : ::testing::Test {
    TempDir dir;
    std::string ref;
    void SetUp() override {
        writeFile(dir / "in/a.txt", "alpha\n");
        const auto r = pack({"-o", "ref.res", "in/a.txt"});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        ref = text(readFile(dir / "ref.res"));
    }
    restest::RunResult pack(std::vector<std::string> args) {
        args.insert(args.begin(), resgen);
        return run(args, dir.path());
    }
    restest::RunResult shell(const std::string& script) {
        return run({"/bin/sh", "-c", script}, dir.path());
    }
};

TEST_F(Output, DashIsStandardOutput) {
    auto r = pack({"-o", "-", "in/a.txt"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, ref);
    r = pack({"extract", "ref.res", "in/a.txt", "-o", "-"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, "alpha\n");
    EXPECT_FALSE(fs::exists(fs::symlink_status(dir / "-")));
}

TEST_F(Output, FifoIsWrittenInPlace) {
    const fs::path fifo = dir / "fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
    // A reader first (non-blocking, so this never hangs): the archive fits the pipe buffer.
    const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    ASSERT_GE(fd, 0) << std::strerror(errno);
    const auto r = pack({"-o", "fifo", "in/a.txt"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    std::string got(ref.size() + 1, '\0');
    const ssize_t n = ::read(fd, got.data(), got.size());
    ::close(fd);
    got.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    EXPECT_EQ(got, ref);
    EXPECT_EQ(kind(fifo), fs::file_type::fifo);
    EXPECT_EQ(entriesIn(dir.path()), 3u);  // in/, ref.res, fifo: no temporary
}

// Makes a character device node in the temporary folder, or says why it cannot be used.
std::string makeDevice(const fs::path& path, unsigned major, unsigned minor) {
    if (::mknod(path.c_str(), S_IFCHR | 0666, ::makedev(major, minor)) != 0)
        return "mknod needs CAP_MKNOD (run as root): " + std::string(std::strerror(errno));
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0)
        return "the temporary folder's file system does not allow devices (nodev?): " +
               std::string(std::strerror(errno));
    ::close(fd);
    return {};
}

TEST_F(Output, DeviceIsWrittenInPlace) {
    if (const auto why = makeDevice(dir / "null", 1, 3); !why.empty()) GTEST_SKIP() << why;
    auto r = pack({"-o", "null", "in/a.txt"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(kind(dir / "null"), fs::file_type::character);
    // /dev/full: the failed write is reported, and the node is still there.
    if (const auto why = makeDevice(dir / "full", 1, 7); !why.empty()) GTEST_SKIP() << why;
    r = pack({"-o", "full", "in/a.txt"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "full: write failed")) << r.err;
    EXPECT_EQ(kind(dir / "full"), fs::file_type::character);
    EXPECT_EQ(entriesIn(dir.path()), 4u);  // in/, ref.res, null, full: no temporary
}

TEST_F(Output, DescriptorNamesAreWrittenThrough) {
    // Standard output is a pipe here: /proc/self/fd/1 names it.
    auto r = shell("{ " + resgen + " -o /proc/self/fd/1 in/a.txt; echo $? > rc; } | cat > p");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(text(readFile(dir / "rc")), "0\n") << r.err;
    EXPECT_EQ(text(readFile(dir / "p")), ref);
    // A regular file the shell opened to append: appended to, not replaced.
    writeFile(dir / "log", "head\n");
    r = shell(resgen + " -o /dev/fd/3 in/a.txt 3>>log && " + resgen +
              " -o /dev/stdout in/a.txt >>log");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(text(readFile(dir / "log")), "head\n" + ref + ref);
    r = shell(resgen + " -o /proc/self/fd/7 in/a.txt");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "/proc/self/fd/7: descriptor 7 is not open")) << r.err;
}

TEST_F(Output, DevNullAndDevStdoutInAPrivateMountNamespace) {
    // A fresh /dev (a tmpfs seen by this process tree only) holds the nodes, so the real ones
    // are safe whatever resgen does. resgen runs only once "ready" is printed.
    const std::string script =
        "mount --make-rprivate / && mount -t tmpfs tmpfs /dev && mknod /dev/null c 1 3 && "
        "ln -s /proc/self/fd/1 /dev/stdout || exit 77\n"
        "echo ready\n" +
        resgen + " -o /dev/null in/a.txt || echo null-failed\n" +
        "test -c /dev/null || echo null-replaced\n" + resgen +
        " -o /dev/stdout in/a.txt | cat > piped\n" +
        "test -L /dev/stdout || echo stdout-replaced\n";
    const auto r = run({"/usr/bin/env", "unshare", "-m", "/bin/sh", "-c", script}, dir.path());
    if (!contains(r.out, "ready"))
        GTEST_SKIP() << "needs a private mount namespace (unshare -m, mount; root): " << r.err;
    EXPECT_EQ(r.out, "ready\n") << r.err;
    EXPECT_EQ(text(readFile(dir / "piped")), ref) << r.err;
}

TEST_F(Output, SymlinkIsFollowed) {
    writeFile(dir / "real.res", "old contents");
    fs::create_symlink("real.res", dir / "link.res");
    auto r = pack({"-o", "link.res", "in/a.txt"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(kind(dir / "link.res"), fs::file_type::symlink);
    EXPECT_EQ(text(readFile(dir / "real.res")), ref);

    // A link to nothing: refused, nothing created either side.
    fs::create_symlink("missing.res", dir / "dangling.res");
    r = pack({"-o", "dangling.res", "in/a.txt"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "dangling.res: a symbolic link to a missing file")) << r.err;
    EXPECT_EQ(kind(dir / "dangling.res"), fs::file_type::symlink);
    EXPECT_FALSE(fs::exists(dir / "missing.res"));
}

// The temporary goes beside the target, so the rename stays on the target's file system, and
// extract follows the same policy (files::Output, as crystals --out does).
TEST_F(Output, LinkTargetInAnotherFolderIsReplacedThere) {
    writeFile(dir / "elsewhere/real.txt", "old");
    fs::create_symlink("elsewhere/real.txt", dir / "link.txt");
    const auto r = pack({"extract", "ref.res", "in/a.txt", "-o", "link.txt"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(kind(dir / "link.txt"), fs::file_type::symlink);
    EXPECT_EQ(text(readFile(dir / "elsewhere/real.txt")), "alpha\n");
    EXPECT_EQ(entriesIn(dir / "elsewhere"), 1u);
    EXPECT_EQ(entriesIn(dir.path()), 4u);  // in/, ref.res, elsewhere/, link.txt: no temporary
}

TEST_F(Output, TerminalIsRefused) {
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0)
        GTEST_SKIP() << "no pseudo-terminal: " << std::strerror(errno);
    const std::string slave = ::ptsname(master);
    const auto r = pack({"-o", slave, "in/a.txt"});
    EXPECT_EQ(kind(slave), fs::file_type::character);  // gone once the master is closed
    ::close(master);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "refusing to write binary data to a terminal")) << r.err;
}

// What a video needs (a file another process writes by name): never a FIFO.
TEST(ReplacingOutput, ReplacesOnlyRegularFiles) {
    TempDir dir;
    const fs::path fifo = dir / "fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
    try {
        files::Output out = files::Output::replacing(fifo);
        out.commit();
        ADD_FAILURE() << "a FIFO was replaced";
    } catch (const res::Error& e) {
        EXPECT_TRUE(contains(e.what(), "not a regular file")) << e.what();
    }
    EXPECT_EQ(kind(fifo), fs::file_type::fifo);
    EXPECT_EQ(entriesIn(dir.path()), 1u);
}

}  // namespace
