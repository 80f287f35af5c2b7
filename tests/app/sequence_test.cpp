// Frame sequences of the real program on lavapipe, under validation: PNG patterns written by the
// encoder threads, --first-frame pieces of one sequence, videos through the real ffmpeg (read
// back with ffprobe), and runs stopped by real signals or by ffmpeg killed half-way. Each test
// runs in a temporary folder of its own (kept when the test fails).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "sequence_support.hpp"
#include "support/image_compare.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

#define EXPECT_CONTAINS(haystack, needle) \
    EXPECT_NE((haystack).find(needle), std::string::npos) << (haystack)

struct Result {
    int status;
    std::string output;  // stdout and stderr
};

class Sequence : public testing::Test {
  protected:
    const fs::path& work() const { return dir_.path(); }

    static std::vector<std::string> command(const std::vector<std::string>& args,
                                            const std::string& size = "160x90") {
        return headlessCommand(args, size);
    }

    Result run(const std::vector<std::string>& argv,
               std::map<std::string, std::optional<std::string>> env = {}) {
        const fs::path log = work() / ("run" + std::to_string(runs_++) + ".log");
        const int status = crystals::test::run(argv, {.cwd = work(), .log = log, .env = env});
        return {status, readFile(log)};
    }

    Result headless(const std::vector<std::string>& args) { return run(command(args)); }

    // ffprobe's value of `entry` for the first video stream (after counting frames).
    static std::string probe(const fs::path& video, const std::string& entry) {
        std::string value = output(
            {"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
             "stream=" + entry, "-of", "default=noprint_wrappers=1:nokey=1", video.string()},
            60.0);
        while (!value.empty() && (value.back() == '\n' || value.back() == '\r')) value.pop_back();
        return value;
    }

    // Frame `index` of `video` decoded by ffmpeg to a PNG.
    fs::path decodedFrame(const fs::path& video, int index) {
        const fs::path png = work() / ("decoded-" + std::to_string(index) + ".png");
        const Result r = run({"ffmpeg", "-v", "error", "-i", video.string(), "-vf",
                              "select=eq(n\\," + std::to_string(index) + ")", "-frames:v", "1",
                              "-y", png.string()});
        EXPECT_EQ(r.status, 0) << r.output;
        return png;
    }

  private:
    TempDir dir_;
    int runs_ = 0;
};

std::string pngName(int frame) {
    char name[32];
    std::snprintf(name, sizeof name, "f-%04d.png", frame);
    return name;
}

// A piece that cannot write names the file of its own first frame, not frame 0's.
TEST_F(Sequence, AMissingFolderIsNamedWithThePiecesFirstFrame) {
    const Result r =
        headless({"--first-frame", "45", "--frames", "2", "--out", "frames/f-%04d.png"});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "cannot write \"frames/f-0045.png\": folder \"frames\" does not");
    EXPECT_EQ(r.output.find("f-0000.png"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(work() / "frames"));
}

TEST_F(Sequence, FirstFrameAndVideoUsageErrors) {
    for (const std::string value : {"-1", "twelve", "1.5", ""}) {
        const Result r = headless({"--first-frame", value, "--out", "f-%04d.png"});
        EXPECT_EQ(r.status, 2) << value;
        EXPECT_CONTAINS(r.output, "--first-frame");
    }
    Result r = headless({"--first-frame", "12", "--out", "one.png"});
    EXPECT_EQ(r.status, 2);
    EXPECT_CONTAINS(r.output, "is one PNG");
    r = headless({"--first-frame", "4294967295", "--frames", "2", "--out", "f-%d.png"});
    EXPECT_EQ(r.status, 2);
    EXPECT_CONTAINS(r.output, "exceed");
    r = run({CRYSTALS_BIN, "--first-frame", "3", "--frames", "2", "--out", "f-%d.png"});
    EXPECT_EQ(r.status, 2);
    EXPECT_CONTAINS(r.output, "--headless");
    r = run({CRYSTALS_BIN, "--frames", "2", "--out", "anim.mp4"});
    EXPECT_EQ(r.status, 2);
    EXPECT_CONTAINS(r.output, "videos are written by --headless runs");
    EXPECT_TRUE(temporariesIn(work()).empty());
}

// Every frame of a pattern, each identical to the same frame written alone, nothing else left.
TEST_F(Sequence, PatternWritesEveryFrameAsTheSingleFileWould) {
    const Result r = headless({"--frames", "8", "--out", "f-%04d.png"});
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output, "wrote 8 frames as f-%04d.png");
    const Result last = headless({"--frames", "8", "--out", "last.png"});
    ASSERT_EQ(last.status, 0) << last.output;
    std::set<std::string> expected = {"last.png", "run0.log", "run1.log"};
    for (int k = 0; k < 8; ++k) expected.insert(pngName(k));
    EXPECT_EQ(namesIn(work()), expected);
    EXPECT_EQ(readFile(work() / pngName(7)), readFile(work() / "last.png"));
    // The frames differ: they are the animation, not one picture eight times.
    EXPECT_NE(readFile(work() / pngName(0)), readFile(work() / pngName(7)));
    const Image image = loadPng(work() / pngName(3));
    EXPECT_EQ(image.width, 160u);
    EXPECT_EQ(image.height, 90u);
}

// Frames 0-47 in one run, and in four pieces of 12 run side by side by GNU parallel: the same
// bytes (events before a piece's first frame still press their keys at their own times).
TEST_F(Sequence, PiecesRunByParallelMatchOneRun) {
    fs::create_directories(work() / "one");
    fs::create_directories(work() / "pieces");
    Result r = headless({"--frames", "48", "--out", (work() / "one" / "f-%04d.png").string()});
    ASSERT_EQ(r.status, 0) << r.output;
    std::vector<std::string> piece = command({"--first-frame", "{}", "--frames", "12", "--out",
                                              (work() / "pieces/f-%04d.png").string()});
    std::vector<std::string> argv = {"parallel", "--will-cite", "--halt", "now,fail=1", "-j", "4"};
    argv.insert(argv.end(), piece.begin(), piece.end());
    argv.insert(argv.end(), {":::", "0", "12", "24", "36"});
    r = run(argv);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(namesIn(work() / "pieces"), namesIn(work() / "one"));
    for (int k = 0; k < 48; ++k) {
        const std::string one = readFile(work() / "one" / pngName(k));
        ASSERT_FALSE(one.empty()) << pngName(k);
        EXPECT_TRUE(one == readFile(work() / "pieces" / pngName(k))) << "frame " << k << " differs";
    }
}

// --turn: frame k is turned k times whatever the first frame, so pieces are the same bytes
// as one run, and the camera does turn (the sky differs from frame to frame).
TEST_F(Sequence, TurningPiecesMatchOneRun) {
    fs::create_directories(work() / "one");
    fs::create_directories(work() / "pieces");
    const std::vector<std::string> turn = {"--turn", "16:3", "--frames"};
    auto args = [&](const std::string& dir, const std::string& frames) {
        std::vector<std::string> a = turn;
        a.insert(a.end(), {frames, "--out", (work() / dir / "f-%04d.png").string()});
        return a;
    };
    Result r = headless(args("one", "6"));
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char* first : {"0", "3"}) {
        std::vector<std::string> piece = args("pieces", "3");
        piece.insert(piece.end(), {"--first-frame", first});
        r = headless(piece);
        ASSERT_EQ(r.status, 0) << r.output;
    }
    for (int k = 0; k < 6; ++k)
        EXPECT_TRUE(readFile(work() / "one" / pngName(k)) ==
                    readFile(work() / "pieces" / pngName(k)))
            << "frame " << k << " differs";
    const Image first = loadPng(work() / "one" / pngName(0));
    const Image last = loadPng(work() / "one" / pngName(5));
    EXPECT_LT(compareImages(last, first, kGoldenTolerance).psnr, 30.0) << "the camera did not turn";
}

// With --overlay too: its frame-time plot counts the frames before a piece as drawn, so a
// piece's frames are the same bytes as one run's (640x360: the plot is on screen).
TEST_F(Sequence, OverlayPieceMatchesOneRun) {
    fs::create_directories(work() / "one");
    fs::create_directories(work() / "piece");
    Result r = run(
        command({"--overlay", "--frames", "6", "--out", (work() / "one" / "f-%04d.png").string()},
                "640x360"));
    ASSERT_EQ(r.status, 0) << r.output;
    r = run(command({"--overlay", "--first-frame", "4", "--frames", "2", "--out",
                     (work() / "piece" / "f-%04d.png").string()},
                    "640x360"));
    ASSERT_EQ(r.status, 0) << r.output;
    for (int k = 4; k < 6; ++k) {
        const std::string one = readFile(work() / "one" / pngName(k));
        ASSERT_FALSE(one.empty()) << pngName(k);
        EXPECT_TRUE(one == readFile(work() / "piece" / pngName(k))) << "frame " << k << " differs";
    }
}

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
    const pid_t pid = spawn(command({"--frames", "1000000", "--out", "anim.webm"}, "64x36"),
                            {.cwd = work(), .log = log});
    const pid_t ffmpeg = streamingFfmpeg(pid, work());
    ASSERT_GT(ffmpeg, 0) << "no ffmpeg writing a temporary after 60 s\n" << readFile(log);
    ASSERT_EQ(::kill(pid, SIGTERM), 0);
    const std::optional<int> status = waitFor(pid, 30);
    if (!status) kill(pid);
    ASSERT_TRUE(status);
    EXPECT_EQ(*status, 143) << readFile(log);
    EXPECT_FALSE(fs::exists(work() / "anim.webm"));
    EXPECT_TRUE(temporariesIn(work()).empty());
    EXPECT_FALSE(fs::exists("/proc/" + std::to_string(ffmpeg) + "/cmdline") &&
                 readFile("/proc/" + std::to_string(ffmpeg) + "/cmdline").find("ffmpeg") !=
                     std::string::npos)
        << "ffmpeg still runs";
}

// On a terminal, progress counts frames within the range: a piece of 6 frames from frame 30
// shows "frame 6/6", never an absolute frame number.
TEST_F(Sequence, ProgressCountsWithinTheRange) {
    const int master = posix_openpt(O_RDWR | O_NOCTTY);
    ASSERT_GE(master, 0);
    ASSERT_EQ(grantpt(master), 0);
    ASSERT_EQ(unlockpt(master), 0);
    const pid_t pid =
        spawn(command({"--first-frame", "30", "--frames", "6", "--out", "f-%d.png"}),
              {.cwd = work(), .log = work() / "stdout.log", .errors = ptsname(master)});
    std::string seen;
    std::optional<int> status;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!(status = waitFor(pid, 0.0)) && std::chrono::steady_clock::now() < deadline) {
        pollfd p{master, POLLIN, 0};
        if (poll(&p, 1, 100) <= 0) continue;
        char buf[4096];
        const ssize_t n = read(master, buf, sizeof buf);
        if (n > 0) seen.append(buf, size_t(n));
    }
    ::close(master);
    if (!status) kill(pid);
    ASSERT_TRUE(status) << "no end within 120 s";
    EXPECT_EQ(*status, 0) << seen;
    EXPECT_CONTAINS(seen, "frame 1/6");
    EXPECT_CONTAINS(seen, "frame 6/6");
    EXPECT_CONTAINS(seen, "frames/s");
    EXPECT_CONTAINS(seen, "s left");
    EXPECT_EQ(seen.find("/36"), std::string::npos) << seen;
    EXPECT_TRUE(fs::exists(work() / "f-35.png"));
    EXPECT_FALSE(fs::exists(work() / "f-29.png"));
}

}  // namespace
