// A long headless run holds constant memory: nothing kept per frame. The real program runs
// 60,000 frames at 64x36 (--effects none, no validation, to keep it quick); its stderr is a
// pseudo-terminal, so that it prints its progress line ("frame K/N") after each frame, and
// the test samples the child's /proc/PID/status RssAnon as each line arrives: the anonymous
// memory at the last frame seen (up to 1,000 frames before the end) must be within 256 KiB of
// that at frame 2,000. (Sampling by frame number rather than by time: the start-up, of unknown
// length, does not blur which frame a sample is. Anonymous memory, not VmRSS: the program gives
// its code's pages back after the first frame (app/shared/resident_pages), and code the run
// reaches later, its last frame's PNG write among it, maps some again from the files: 0.8 MiB
// of VmRSS over this run that nothing keeps.)
#include <gtest/gtest.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <optional>
#include <string>

#include "support/process.hpp"
#include "support/pseudo_terminal.hpp"
#include "support/temp_dir.hpp"

using namespace crystals::test;

namespace {

constexpr long kFrames = 60000;
constexpr long kBaselineFrame = 2000;
// The samples end this many frames before the last: the last frame's PNG write allocates the
// encoder's tables once (half a MiB of code pairs), which is not memory kept per frame, and a
// sample is read a few frames after its line was written.
constexpr long kEndFrames = 1000;
constexpr long kAllowedGrowthKiB = 256;

// RssAnon in KiB; nullopt once the process is gone (or a zombie).
std::optional<long> residentKiB(pid_t pid) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("RssAnon:", 0) == 0) return std::stol(line.substr(8));
    return std::nullopt;
}

// The last "frame K/" in `text`, or -1.
long lastFrameIn(const std::string& text) {
    const size_t at = text.rfind("frame ");
    if (at == std::string::npos) return -1;
    long k = -1;
    if (std::sscanf(text.c_str() + at, "frame %ld/", &k) != 1) return -1;
    return k;
}

TEST(ConstantMemory, LongHeadlessRunHoldsItsMemory) {
    TempDir dir;
    const int master = openTerminalMaster();
    ASSERT_GE(master, 0);
    const std::string terminal = ptsname(master);

    const pid_t pid = spawn(
        {CRYSTALS_BIN, "--headless", "--gpu", "llvmpipe", "--size", "64x36", "--effects", "none",
         "--frames", std::to_string(kFrames), "--out", (dir.path() / "last.png").string()},
        {.cwd = dir.path(), .log = dir.path() / "stdout.log", .errors = terminal});
    long baseFrame = -1, baseKiB = 0, lastFrame = -1, lastKiB = 0;
    std::string tail;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(240);
    std::optional<int> status;
    while (!(status = waitFor(pid, 0.0))) {
        if (std::chrono::steady_clock::now() > deadline) {
            kill(pid);
            FAIL() << "the run did not end within 240 s; last frame seen " << lastFrame;
        }
        pollfd p{master, POLLIN, 0};
        if (poll(&p, 1, 100) <= 0) continue;
        char buf[4096];
        const ssize_t n = read(master, buf, sizeof buf);
        if (n <= 0) continue;
        tail = (tail + std::string(buf, size_t(n)));
        if (tail.size() > 256) tail.erase(0, tail.size() - 256);
        const long k = lastFrameIn(tail);
        const std::optional<long> rss = residentKiB(pid);
        if (k < 0 || !rss) continue;
        if (baseFrame < 0 && k >= kBaselineFrame) {
            baseFrame = k;
            baseKiB = *rss;
        }
        if (k > kFrames - kEndFrames) continue;  // the last frame's PNG write, below
        lastFrame = k;
        lastKiB = *rss;
    }
    close(master);
    ASSERT_EQ(*status, 0) << readFile(dir.path() / "stdout.log");
    ASSERT_GE(baseFrame, 0) << "no progress line reached frame " << kBaselineFrame;
    ASSERT_GE(lastFrame, kFrames * 9 / 10) << "the last progress lines were not seen";

    const double slope = double(lastKiB - baseKiB) * 1024.0 / double(lastFrame - baseFrame);
    std::printf("RssAnon %ld KiB at frame %ld, %ld KiB at frame %ld: %.2f bytes/frame\n", baseKiB,
                baseFrame, lastKiB, lastFrame, slope);
    EXPECT_LE(lastKiB - baseKiB, kAllowedGrowthKiB)
        << "the run grew by " << (lastKiB - baseKiB) << " KiB (" << slope << " bytes/frame)";
}

}  // namespace
