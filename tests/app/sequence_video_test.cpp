// Frame sequences as videos through the real ffmpeg (read back with ffprobe): every frame at
// 60 per second in MP4, WebM and GIF; without ffmpeg, at an odd size, with ffmpeg killed half-way.
#include "sequence_fixture.hpp"

namespace {

using namespace sequence_tests;

TEST_F(Sequence, Mp4HoldsEveryFrameAt60PerSecond) {
    const Result r = headless({"--frames", "30", "--out", "anim.mp4"});
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output, "wrote 30 frames to anim.mp4");
    const fs::path video = work() / "anim.mp4";
    EXPECT_EQ(probe(video, "codec_name"), "h264");
    EXPECT_EQ(probe(video, "nb_read_frames"), "30");
    EXPECT_EQ(probe(video, "width"), "160");
    EXPECT_EQ(probe(video, "height"), "90");
    EXPECT_EQ(probe(video, "r_frame_rate"), "60/1");
    EXPECT_TRUE(temporariesIn(work()).empty());

    // Frame 20 decoded against the PNG of frame 20: H.264 at CRF 18 in 4:2:0 is lossy, so
    // the tolerance is a codec's (PSNR >= 30 dB, a few percent of pixels over 24 levels),
    // which a wrong frame (frame 10: the crystals elsewhere) or a flipped picture fails.
    const Result png = headless({"--first-frame", "20", "--frames", "1", "--out", "p-%d.png"});
    ASSERT_EQ(png.status, 0) << png.output;
    const crystals::test::Tolerance lossy{24, 0.05, 30.0};
    const Image decoded = loadPng(decodedFrame(video, 20));
    const CompareResult same = compareImages(decoded, loadPng(work() / "p-20.png"), lossy);
    EXPECT_TRUE(same.passed) << same.summary;
    const Image other = loadPng(decodedFrame(video, 0));
    EXPECT_FALSE(compareImages(other, loadPng(work() / "p-20.png"), lossy).passed);
}

TEST_F(Sequence, WebmAndGifHoldEveryFrame) {
    Result r = headless({"--frames", "12", "--out", "anim.webm"});
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(probe(work() / "anim.webm", "codec_name"), "vp9");
    EXPECT_EQ(probe(work() / "anim.webm", "nb_read_frames"), "12");
    EXPECT_EQ(probe(work() / "anim.webm", "width"), "160");
    EXPECT_EQ(probe(work() / "anim.webm", "r_frame_rate"), "60/1");
    r = headless({"--frames", "12", "--out", "anim.gif"});
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(probe(work() / "anim.gif", "codec_name"), "gif");
    // 12 frames at 60 frames/s are 0.2 s: 10 frames at 50 frames/s, a GIF's nearest rate.
    EXPECT_EQ(probe(work() / "anim.gif", "nb_read_frames"), "10");
    EXPECT_EQ(probe(work() / "anim.gif", "avg_frame_rate"), "50/1");
    EXPECT_EQ(probe(work() / "anim.gif", "height"), "90");
    EXPECT_TRUE(temporariesIn(work()).empty());
}

TEST_F(Sequence, VideoWithoutFfmpegFailsAtOnceNamingThePackage) {
    const Result r = run(command({"--frames", "3", "--out", "anim.mp4"}),
                         {{"PATH", (work() / "no-programs-here").string()}});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "ffmpeg");
    EXPECT_CONTAINS(r.output, "Debian package ffmpeg");
    EXPECT_EQ(namesIn(work()), std::set<std::string>{"run0.log"});
}

// Options that do not go together: a usage error (exit 2).
TEST_F(Sequence, OddSizeMp4IsRefusedBeforeRendering) {
    const Result r = run(command({"--out", "anim.mp4"}, "161x90"));
    EXPECT_EQ(r.status, 2);
    EXPECT_CONTAINS(r.output, "even width and height");
    EXPECT_FALSE(fs::exists(work() / "anim.mp4"));
}

// ffmpeg killed while frames stream to it: an error naming ffmpeg, exit 1, soon; no video and
// no temporary left.
TEST_F(Sequence, FfmpegKilledHalfWayIsAnError) {
    const fs::path log = work() / "killed.log";
    const pid_t pid = spawn(command({"--frames", "1000000", "--out", "anim.mp4"}, "64x36"),
                            {.cwd = work(), .log = log});
    const pid_t ffmpeg = streamingFfmpeg(pid, work());
    ASSERT_GT(ffmpeg, 0) << "no ffmpeg writing a temporary after 60 s\n"
                         << readFile(log);  // frames are flowing
    ASSERT_EQ(::kill(ffmpeg, SIGKILL), 0);
    const std::optional<int> status = waitFor(pid, 30);
    if (!status) kill(pid);
    ASSERT_TRUE(status) << "crystals did not end after ffmpeg was killed";
    EXPECT_EQ(*status, 1) << readFile(log);
    EXPECT_CONTAINS(readFile(log), "ffmpeg ended before the video was complete");
    EXPECT_CONTAINS(readFile(log), "killed by signal 9");
    EXPECT_FALSE(fs::exists(work() / "anim.mp4"));
    EXPECT_TRUE(temporariesIn(work()).empty());
}

}  // namespace
