// Outputs that can block, from the real program (lavapipe, validation on): a FIFO that no one
// reads where a single PNG goes, where a frame of a pattern goes (also with --skip-existing),
// and a pipe on standard output that no one reads; a video, which needs a file, refuses one. Each
// time the run waits on it for good; a real SIGINT or SIGTERM then ends the run within seconds with
// 130 or 143 (docs/rendering.md, "Interrupting"), the FIFO left a FIFO and no temporary behind.
// Every wait is bounded.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sequence_support.hpp"
#include "support/logged_runs.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

class BlockingOutput : public LoggedRuns {
  protected:
    void makeFifo(const std::string& name) const {
        ASSERT_EQ(::mkfifo((work() / name).c_str(), 0600), 0) << std::strerror(errno);
    }

    // Runs `args` (frames counted by --progress 1f on standard error), waits until the run
    // holds its last frame (the line of the one before came, then a second), sends `signal`
    // and expects the exit status 128 + signal within 20 s.
    void expectSignalEndsTheWait(const std::vector<std::string>& args, int signal,
                                 const std::string& size = "64x36",
                                 const fs::path& stdoutPath = {}) {
        const fs::path errors = work() / "stderr.log";
        std::vector<std::string> all = args;
        all.insert(all.end(), {"--frames", "3", "--progress", "1f"});
        const pid_t pid = spawn(headlessCommand(all, size),
                                {.cwd = work(),
                                 .log = stdoutPath.empty() ? work() / "stdout.log" : stdoutPath,
                                 .errors = errors,
                                 .env = {{"CRYSTALS_PROGRESS", std::nullopt}}});
        std::optional<int> early;
        const bool came = waitUntil(
            [&] {
                return readFile(errors).find("frames=2/3") != std::string::npos ||
                       (early = waitFor(pid, 0.0));
            },
            120);
        if (!came) kill(pid);
        ASSERT_TRUE(came) << "no second frame in 120 s\n" << readFile(errors);
        ASSERT_FALSE(early) << "exited " << *early << "\n" << readFile(errors);
        std::this_thread::sleep_for(std::chrono::seconds(1));
        ASSERT_FALSE(waitFor(pid, 0.0)) << "the run did not wait\n" << readFile(errors);
        ASSERT_EQ(::kill(pid, signal), 0);
        const std::optional<int> status = waitFor(pid, 20);
        if (!status) kill(pid);
        ASSERT_TRUE(status) << "still running 20 s after the signal\n" << readFile(errors);
        const std::string log = readFile(errors);
        EXPECT_EQ(*status, 128 + signal) << log;
        EXPECT_NE(log.find("state=stopped"), std::string::npos) << log;
        EXPECT_TRUE(temporariesIn(work()).empty());
    }

    bool isFifo(const std::string& name) const {
        struct stat st {};
        return ::lstat((work() / name).c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
    }
};

// --out one.png, a FIFO without a reader: the last frame waits for one; SIGINT ends it.
TEST_F(BlockingOutput, ASinglePngToAFifoWithoutAReader) {
    makeFifo("one.png");
    expectSignalEndsTheWait({"--out", "one.png"}, SIGINT);
    EXPECT_TRUE(isFifo("one.png"));
}

// A pattern whose frame 1 is a FIFO: its encoder waits; SIGTERM ends the run, the frames
// before it on disk.
TEST_F(BlockingOutput, AFrameOfAPatternToAFifo) {
    makeFifo("f-0001.png");
    expectSignalEndsTheWait({"--out", "f-%04d.png"}, SIGTERM);
    EXPECT_TRUE(isFifo("f-0001.png"));
    EXPECT_TRUE(fs::is_regular_file(work() / "f-0000.png"));
}

// --skip-existing finds a FIFO in its range: not a complete frame, drawn again, written in
// place, where it waits; SIGTERM ends it.
TEST_F(BlockingOutput, AFifoInAResumedRange) {
    makeFifo("f-0001.png");
    expectSignalEndsTheWait({"--out", "f-%04d.png", "--skip-existing"}, SIGTERM);
    EXPECT_TRUE(isFifo("f-0001.png"));
}

// --out - into a pipe (here a FIFO held open for reading, never read) that a 320x180 PNG
// (about 85 KB) fills past its 64 KiB: the write waits; SIGTERM ends it.
TEST_F(BlockingOutput, StandardOutputToAPipeNoOneReads) {
    makeFifo("pipe");
    const int reader = ::open((work() / "pipe").c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    ASSERT_GE(reader, 0) << std::strerror(errno);
    expectSignalEndsTheWait({"--out", "-"}, SIGTERM, "320x180", work() / "pipe");
    ::close(reader);
}

// A video is written by ffmpeg into a temporary file renamed over its name: a FIFO there is
// refused at once, before any rendering, instead of waiting for a reader (its pipe to ffmpeg
// is polled with the signal, Sequence.SigtermLeavesNoHalfVideo).
TEST_F(BlockingOutput, AVideoToAFifoIsRefusedAtOnce) {
    makeFifo("anim.webm");
    const fs::path log = work() / "video.log";
    const int status = run(headlessCommand({"--frames", "3", "--out", "anim.webm"}, "64x36"),
                           {.cwd = work(), .log = log}, 60);
    EXPECT_EQ(status, 1) << readFile(log);
    EXPECT_NE(readFile(log).find("not a regular file"), std::string::npos) << readFile(log);
    EXPECT_TRUE(isFifo("anim.webm"));
}

}  // namespace
