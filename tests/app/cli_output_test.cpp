// --out on the command line: patterns and progress on a terminal, standard output (- and
// /dev/stdout), the names it writes, FIFOs, character devices and symbolic links.
#include "cli_fixture.hpp"

namespace {

using namespace cli_tests;

TEST_F(Cli, PatternWritesEveryFrameQuietlyWhenNotATerminal) {
    const fs::path dir = work() / "seq";
    fs::create_directories(dir);
    auto r = headless({"--frames", "3", "--out", (dir / "frame-%02d.png").string()});
    EXPECT_EQ(r.status, 0) << r.output;
    for (const char* name : {"frame-00.png", "frame-01.png", "frame-02.png"})
        EXPECT_TRUE(fs::exists(dir / name)) << name;
    EXPECT_FALSE(fs::exists(dir / "frame-03.png"));
    EXPECT_EQ(r.output.find("frames/s"), std::string::npos) << "progress shown off a terminal";
}

// On a terminal (script(1) gives the run one): the progress line is ended before the closing
// "wrote ..." line, which starts a line of its own, and the progress is not printed again.
TEST_F(Cli, ProgressOnATerminalEndsBeforeTheClosingLine) {
    const fs::path dir = work() / "tty";
    fs::create_directories(dir);
    std::string command;
    for (const std::string& a :
         headlessArgs({"--frames", "3", "--out", (dir / "frame-%02d.png").string()}))
        command += "'" + a + "' ";
    const fs::path typescript = work() / "typescript", log = work() / "script.log";
    const int status = crystals::test::run(
        {"/usr/bin/script", "-qfec", command, typescript.string()}, {.cwd = work(), .log = log});
    ASSERT_EQ(status, 0) << readFile(log);
    const std::string text = readFile(typescript);
    EXPECT_CONTAINS(text, "frame 3/3");  // the progress was shown
    const size_t wrote = text.find("] wrote 3 frames");
    ASSERT_NE(wrote, std::string::npos) << text;
    const size_t lineStart = text.rfind('\n', wrote);
    ASSERT_NE(lineStart, std::string::npos) << text;
    EXPECT_EQ(text.substr(lineStart, wrote - lineStart).find("frames/s"), std::string::npos)
        << "the closing line is glued onto the progress line:\n"
        << text;
    EXPECT_EQ(text.find("frames/s", wrote), std::string::npos)
        << "the progress line is printed after the closing line:\n"
        << text;
}

TEST_F(Cli, OutDashWritesOnePngToStandardOutputAndLogsElsewhere) {
    const auto r = crystals::test::capture(headlessArgs({"--out", "-"}), {.cwd = work()});
    EXPECT_EQ(r.status, 0) << r.err;
    expectOnlyAPng(r.out);
    EXPECT_FALSE(fs::exists(work() / "-"));
}

TEST_F(Cli, OutNamingOurStandardOutputWritesThroughIt) {
    // /dev/stdout (a link to /proc/self/fd/1) goes the same way; that name is not tried here
    // because the old behaviour renamed a file over /dev/stdout itself.
    const auto r =
        crystals::test::capture(headlessArgs({"--out", "/proc/self/fd/1"}), {.cwd = work()});
    EXPECT_EQ(r.status, 0) << r.err;
    expectOnlyAPng(r.out);
}

TEST_F(Cli, PatternOnStandardOutputIsAUsageError) {
    for (const char* out : {"-%d.png", "/dev/fd/%d"}) {
        const auto r = headless({"--out", out});
        EXPECT_EQ(r.status, 2) << out;
        EXPECT_CONTAINS(r.output, "--out");
        EXPECT_CONTAINS(r.output, out);
    }
}

// A name whose extension is not one crystals writes, a pattern for a video and --out with
// --benchmark are usage errors naming --out, what was given and what it takes; nothing is
// written. Extensions match in any case.
TEST_F(Cli, OutNamesWhatItWrites) {
    for (const char* out : {"x.avi", "x.jpg", "x", "v-%03d.mp4"}) {
        const auto r = headless({"--out", out});
        EXPECT_EQ(r.status, 2) << out << "\n" << r.output;
        EXPECT_CONTAINS(r.output, std::string("--out: expected a "));
        EXPECT_CONTAINS(r.output, std::string("got \"") + out + "\"");
        EXPECT_CONTAINS(r.output, "ending in .png");
    }
    EXPECT_CONTAINS(headless({"--out", "x.avi"}).output, ".png (one PNG), .mp4, .webm or .gif");
    const auto bench =
        run({"--benchmark", "--gpu", "llvmpipe", "--size", "64x36", "--out", "b.png"});
    EXPECT_EQ(bench.status, 2) << bench.output;
    EXPECT_CONTAINS(bench.output, "--out b.png: --benchmark takes no --out");
    for (const char* name : {"x.avi", "x.jpg", "x", "v-%03d.mp4", "v-000.mp4", "b.png"})
        EXPECT_FALSE(fs::exists(work() / name)) << name;
    const auto upper = headless({"--out", "SHOT.PNG"});
    ASSERT_EQ(upper.status, 0) << upper.output;
    expectOnlyAPng(readFile(work() / "SHOT.PNG"));
}

TEST_F(Cli, OutFifoIsWrittenInPlaceForItsReader) {
    const fs::path fifo = work() / "frames.fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
    // Opened for reading first, without waiting, so that the writer's open never blocks.
    const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    ASSERT_GE(fd, 0) << std::strerror(errno);
    std::vector<std::string> args = headlessArgs({"--out", fifo.string()});
    const pid_t pid = crystals::test::spawn(args, {.cwd = work(), .log = work() / "fifo.log"});
    std::string got;
    std::optional<int> status;
    auto drain = [&] {
        char buffer[65536];
        for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) got.append(buffer, n);
    };
    // Until it exits, at most 300 s; poll returns at once (POLLHUP) while no writer has it open.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
    while (!status && std::chrono::steady_clock::now() < deadline) {
        pollfd p{fd, POLLIN, 0};
        ::poll(&p, 1, 50);
        drain();
        status = crystals::test::waitFor(pid, 0.01);
    }
    if (!status) crystals::test::kill(pid);
    drain();
    ::close(fd);
    ASSERT_TRUE(status) << "crystals did not finish";
    EXPECT_EQ(*status, 0) << readFile(work() / "fifo.log");
    struct stat st {};
    ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced";
    expectOnlyAPng(got);
}

TEST_F(Cli, OutCharacterDeviceIsWrittenInPlace) {
    const fs::path device = work() / "null";
    if (::mknod(device.c_str(), S_IFCHR | 0666, ::makedev(1, 3)) != 0)
        GTEST_SKIP() << "mknod of a character device (1,3) refused: " << std::strerror(errno)
                     << " (needs root with CAP_MKNOD)";
    const auto r = headless({"--out", device.string()});
    EXPECT_EQ(r.status, 0) << r.output;
    struct stat st {};
    ASSERT_EQ(::lstat(device.c_str(), &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device node was replaced by a file";
}

// The one file policy (docs/architecture.md#file-outputs), as resgen -o: a link is kept and its
// target replaced, the temporary beside the target; a link to nothing is refused before
// rendering, nothing created.
TEST_F(Cli, OutLinkIsKeptAndItsTargetReplaced) {
    fs::create_directories(work() / "renders");
    writeFile(work() / "renders" / "shot.png", "old");
    fs::create_symlink("renders/shot.png", work() / "link.png");
    auto r = headless({"--out", "link.png"});
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::is_symlink(work() / "link.png")) << "the link was replaced by a file";
    expectOnlyAPng(readFile(work() / "renders" / "shot.png"));
    EXPECT_EQ(std::distance(fs::directory_iterator(work() / "renders"), fs::directory_iterator()),
              1)
        << "a temporary is left beside the target";

    fs::create_symlink("renders/missing.png", work() / "dangling.png");
    r = headless({"-l", "0", "--out", "dangling.png"});
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_CONTAINS(r.output, "cannot write \"dangling.png\": a symbolic link to a missing file");
    EXPECT_EQ(r.output.find("device:"), std::string::npos) << "rendered first: " << r.output;
    EXPECT_TRUE(fs::is_symlink(work() / "dangling.png"));
    EXPECT_FALSE(fs::exists(work() / "renders" / "missing.png"));
}

}  // namespace
