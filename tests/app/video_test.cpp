// Outputs that cannot be completed, with the real program, ffmpeg and kernel: a full disk
// (stood in for by RLIMIT_FSIZE, which needs no root: with SIGXFSZ ignored, a write past the
// limit fails with EFBIG as one to a full disk fails with ENOSPC), and an ffmpeg that stops
// reading (SIGSTOP) while crystals gets SIGINT. Nothing incomplete may be left under the
// final name or reported as written.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

#include "sequence_support.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

#define EXPECT_CONTAINS(haystack, needle) \
    EXPECT_NE((haystack).find(needle), std::string::npos) << (haystack)

// Files may grow to 4 KiB: far less than any frame or video below, more than the log.
constexpr const char* kFileLimitBlocks = "8";  // of 512 bytes, as ulimit -f counts

// The bytes in the pipe on standard input of `pid`, read through a new read end of the pipe
// (/proc/PID/fd/0) that reads nothing; -1 when it cannot be opened.
int bytesWaitingOnInput(pid_t pid) {
    const std::string input = "/proc/" + std::to_string(pid) + "/fd/0";
    const int fd = ::open(input.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return -1;
    int bytes = -1;
    if (::ioctl(fd, FIONREAD, &bytes) != 0) bytes = -1;
    ::close(fd);
    return bytes;
}

class Video : public testing::Test {
  protected:
    const fs::path& work() const { return dir_.path(); }

    // `argv` under a shell that limits the size of every file it and its children write
    // (ulimit -f) and ignores SIGXFSZ, so that such writes fail instead of killing them.
    static std::vector<std::string> onAFullDisk(const std::vector<std::string>& argv) {
        std::vector<std::string> all = {
            "/bin/sh", "-c",
            std::string("ulimit -f ") + kFileLimitBlocks + " && trap '' XFSZ && exec \"$@\"", "sh"};
        all.insert(all.end(), argv.begin(), argv.end());
        return all;
    }

    std::pair<int, std::string> run(const std::vector<std::string>& argv) {
        const fs::path log = work() / "run.log";
        const int status = crystals::test::run(argv, {.cwd = work(), .log = log});
        return {status, readFile(log)};
    }

    void writeOld(const fs::path& path) { std::ofstream(path) << "old"; }

  private:
    TempDir dir_;
};

// ffmpeg 5 reports "Error writing trailer ... File too large" and exits 0 unless told
// -xerror: the video must not be renamed into place nor reported.
TEST_F(Video, FullDiskVideoIsAnErrorQuotingFfmpegAndKeepsTheOldFile) {
    for (const std::string name : {"v.mp4", "v.webm", "v.gif"}) {
        writeOld(work() / name);
        const auto [status, log] =
            run(onAFullDisk(headlessCommand({"--frames", "30", "--out", name})));
        EXPECT_EQ(status, 1) << name << "\n" << log;
        EXPECT_CONTAINS(log, "cannot write \"" + name + "\"");
        EXPECT_CONTAINS(log, "ffmpeg said:");
        EXPECT_CONTAINS(log, "File too large");
        EXPECT_EQ(log.find("wrote"), std::string::npos) << log;
        EXPECT_EQ(readFile(work() / name), "old") << name;
        EXPECT_TRUE(temporariesIn(work()).empty());
    }
}

// The PNG writers likewise: no frame of a pattern, and no single PNG, is renamed into place
// or reported when its write failed.
TEST_F(Video, FullDiskPngsAreErrorsAndLeaveNoFrame) {
    auto [status, log] = run(onAFullDisk(headlessCommand({"--frames", "3", "--out", "f-%d.png"})));
    EXPECT_EQ(status, 1) << log;
    EXPECT_CONTAINS(log, "File too large");
    EXPECT_EQ(log.find("wrote"), std::string::npos) << log;
    EXPECT_EQ(namesIn(work()), std::set<std::string>{"run.log"});

    writeOld(work() / "one.png");
    std::tie(status, log) = run(onAFullDisk(headlessCommand({"--out", "one.png"})));
    EXPECT_EQ(status, 1) << log;
    EXPECT_CONTAINS(log, "cannot write \"one.png\": File too large");
    EXPECT_EQ(log.find("wrote"), std::string::npos) << log;
    EXPECT_EQ(readFile(work() / "one.png"), "old");
    EXPECT_TRUE(temporariesIn(work()).empty());
}

// An ffmpeg that stops reading (stopped, here) fills the pipe; SIGINT must still end the run
// at once (within about a second: 5 s before the test fails), exit 130, leave no video and
// no temporary, and leave no ffmpeg behind.
TEST_F(Video, SigintEndsARunWhoseFfmpegStoppedReading) {
    const fs::path log = work() / "stopped.log";
    const pid_t pid = spawn(headlessCommand({"--frames", "1000000", "--out", "anim.mp4"}, "64x36"),
                            {.cwd = work(), .log = log});
    const pid_t ffmpeg = streamingFfmpeg(pid, work());
    ASSERT_GT(ffmpeg, 0) << "no ffmpeg writing a temporary after 60 s\n" << readFile(log);
    ASSERT_EQ(::kill(ffmpeg, SIGSTOP), 0);
    // The pipe (64 KiB, a few frames) fills, and crystals' writer then waits on it.
    ASSERT_TRUE(waitUntil([&] { return bytesWaitingOnInput(ffmpeg) >= 48 * 1024; }, 60))
        << "the pipe to the stopped ffmpeg did not fill\n"
        << readFile(log);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ASSERT_EQ(::kill(pid, SIGINT), 0);
    const std::optional<int> status = waitFor(pid, 5);
    if (!status) kill(pid);
    if (::kill(ffmpeg, 0) == 0 &&
        readFile("/proc/" + std::to_string(ffmpeg) + "/cmdline").find("ffmpeg") !=
            std::string::npos) {
        ::kill(ffmpeg, SIGKILL);
        ADD_FAILURE() << "ffmpeg still runs";
    }
    ASSERT_TRUE(status) << "crystals did not end within 5 s of SIGINT\n" << readFile(log);
    EXPECT_EQ(*status, 130) << readFile(log);
    EXPECT_FALSE(fs::exists(work() / "anim.mp4"));
    EXPECT_TRUE(temporariesIn(work()).empty());
}

}  // namespace
