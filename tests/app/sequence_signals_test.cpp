// Frame sequences stopped by real signals: SIGINT leaves only complete PNGs, SIGTERM no half
// video.
#include "sequence_fixture.hpp"

namespace {

using namespace sequence_tests;

// SIGINT during a PNG sequence: the frames queued are finished, exit 130, only whole files
// (frames 0..n-1, each a complete PNG), no temporary.
TEST_F(Sequence, SigintLeavesOnlyCompletePngs) {
    const fs::path log = work() / "interrupted.log";
    fs::create_directories(work() / "frames");
    const pid_t pid = spawn(command({"--frames", "1000000", "--out", "frames/f-%04d.png"}, "64x36"),
                            {.cwd = work(), .log = log});
    ASSERT_TRUE(waitUntil([&] { return namesIn(work() / "frames").size() >= 5; }, 60))
        << readFile(log);
    ASSERT_EQ(::kill(pid, SIGINT), 0);
    const std::optional<int> status = waitFor(pid, 30);
    if (!status) kill(pid);
    ASSERT_TRUE(status);
    EXPECT_EQ(*status, 130) << readFile(log);
    EXPECT_CONTAINS(readFile(log), "Interrupt");
    const std::set<std::string> names = namesIn(work() / "frames");
    EXPECT_TRUE(temporariesIn(work() / "frames").empty());
    int k = 0;
    for (const std::string& name : names) {
        EXPECT_EQ(name, pngName(k)) << "frames missing before " << name;
        EXPECT_NO_THROW(loadPng(work() / "frames" / name)) << name;
        ++k;
    }
}

// SIGTERM during a video: exit 143, no video at the destination (it would be cut short), no
// temporary, ffmpeg gone.
TEST_F(Sequence, SigtermLeavesNoHalfVideo) {
    const fs::path log = work() / "terminated.log";
    const auto [pid, ffmpeg] = startEndlessVideo("anim.webm", work(), log);
    ASSERT_GT(ffmpeg, 0) << "no ffmpeg writing a temporary after 60 s\n" << readFile(log);
    ASSERT_EQ(::kill(pid, SIGTERM), 0);
    const std::optional<int> status = waitFor(pid, 30);
    if (!status) kill(pid);
    ASSERT_TRUE(status);
    EXPECT_EQ(*status, 143) << readFile(log);
    EXPECT_FALSE(fs::exists(work() / "anim.webm"));
    EXPECT_TRUE(temporariesIn(work()).empty());
    EXPECT_FALSE(isFfmpeg(ffmpeg)) << "ffmpeg still runs";
}

}  // namespace
