// Outputs that cannot be completed, with the real program, ffmpeg and kernel: a full disk, and
// an ffmpeg that stops reading (SIGSTOP) while crystals gets SIGINT. Nothing incomplete may be
// left under the final name or reported as written. The full disk is what the writer under
// test sees and nothing else: ffmpeg runs under RLIMIT_FSIZE (with SIGXFSZ ignored, a write
// past the limit fails with EFBIG as one to a full disk fails with ENOSPC), and crystals' own
// PNGs go to a 16 KiB tmpfs in a mount namespace of the run's own (as root). A limit on
// crystals itself would also limit the driver: Mesa 25's lavapipe backs device memory with
// memfd files, and its first image past the limit is a SIGBUS.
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
#include "support/expect_contains.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

using Env = std::map<std::string, std::optional<std::string>>;

// ffmpeg's files may grow to 4 KiB: far less than any video below.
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

    // A PATH whose ffmpeg is the real one under `ulimit -f` with SIGXFSZ ignored, so that
    // its writes past the limit fail instead of killing it.
    Env ffmpegOnAFullDisk() const {
        const fs::path bin = work() / "bin";
        fs::create_directories(bin);
        const std::string real = whichFfmpeg();
        std::ofstream(bin / "ffmpeg") << "#!/bin/sh\nulimit -f " << kFileLimitBlocks
                                      << " && trap '' XFSZ && exec " << real << " \"$@\"\n";
        fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
        const char* path = std::getenv("PATH");
        return {{"PATH", bin.string() + ":" + (path ? path : "/usr/bin:/bin")}};
    }

    static std::string whichFfmpeg() {
        for (const char* dir : {"/usr/bin", "/usr/local/bin", "/bin"})
            if (fs::exists(fs::path(dir) / "ffmpeg")) return std::string(dir) + "/ffmpeg";
        return "ffmpeg";
    }

    // `argv` run in `folder` of a 16 KiB tmpfs, mounted in a mount namespace of its own with an
    // old one.png in it; the shell then lists the folder and prints one.png, after the run's
    // own output: "status=N", "names: a b", "one.png: TEXT".
    static std::vector<std::string> inAFullFolder(const std::vector<std::string>& argv) {
        std::vector<std::string> all = {
            "unshare",
            "--mount",
            "--propagation",
            "private",
            "/bin/sh",
            "-c",
            "mkdir -p full && mount -t tmpfs -o size=16k crystals-full full && cd full && "
            "echo old > one.png && \"$@\"; s=$?; echo \"status=$s\"; "
            "echo \"names:\" $(ls -A | sort); echo \"one.png: $(cat one.png)\"",
            "sh"};
        all.insert(all.end(), argv.begin(), argv.end());
        return all;
    }

    std::pair<int, std::string> run(const std::vector<std::string>& argv, Env env = {}) {
        const fs::path log = work() / "run.log";
        const int status = crystals::test::run(argv, {.cwd = work(), .log = log, .env = env});
        return {status, readFile(log)};
    }

    void writeOld(const fs::path& path) { std::ofstream(path) << "old"; }

  private:
    TempDir dir_;
};

// ffmpeg 5 reports "Error writing trailer ... File too large" and exits 0 unless told
// -xerror (ffmpeg 7 exits non-zero): the video must not be renamed into place nor reported.
TEST_F(Video, FullDiskVideoIsAnErrorQuotingFfmpegAndKeepsTheOldFile) {
    for (const std::string name : {"v.mp4", "v.webm", "v.gif"}) {
        writeOld(work() / name);
        const auto [status, log] =
            run(headlessCommand({"--frames", "30", "--out", name}), ffmpegOnAFullDisk());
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
    if (::geteuid() != 0) GTEST_SKIP() << "needs root: mounts a tmpfs in a namespace of its own";
    auto [status, log] =
        run(inAFullFolder(headlessCommand({"--frames", "3", "--out", "f-%d.png"})));
    EXPECT_EQ(status, 0) << log;  // the shell's, after its report
    EXPECT_CONTAINS(log, "status=1\n");
    EXPECT_CONTAINS(log, "No space left on device");
    EXPECT_EQ(log.find("wrote"), std::string::npos) << log;
    EXPECT_CONTAINS(log, "names: one.png\n");  // no frame, no temporary

    std::tie(status, log) = run(inAFullFolder(headlessCommand({"--out", "one.png"})));
    EXPECT_CONTAINS(log, "status=1\n");
    EXPECT_CONTAINS(log, "cannot write \"one.png\": No space left on device");
    EXPECT_EQ(log.find("wrote"), std::string::npos) << log;
    EXPECT_CONTAINS(log, "names: one.png\n");
    EXPECT_CONTAINS(log, "one.png: old\n");
}

// An ffmpeg that stops reading (stopped, here) fills the pipe; SIGINT must still end the run
// at once (within about a second: 5 s before the test fails), exit 130, leave no video and
// no temporary, and leave no ffmpeg behind.
TEST_F(Video, SigintEndsARunWhoseFfmpegStoppedReading) {
    const fs::path log = work() / "stopped.log";
    // Not a structured binding: the lambda below captures ffmpeg (clang 14 cannot).
    const EndlessVideo video = startEndlessVideo("anim.mp4", work(), log);
    const pid_t pid = video.crystals, ffmpeg = video.ffmpeg;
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
    if (isFfmpeg(ffmpeg)) {
        ::kill(ffmpeg, SIGKILL);
        ADD_FAILURE() << "ffmpeg still runs";
    }
    ASSERT_TRUE(status) << "crystals did not end within 5 s of SIGINT\n" << readFile(log);
    EXPECT_EQ(*status, 130) << readFile(log);
    EXPECT_FALSE(fs::exists(work() / "anim.mp4"));
    EXPECT_TRUE(temporariesIn(work()).empty());
}

}  // namespace
