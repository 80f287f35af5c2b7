// Frame sequences of the real program on lavapipe, under validation: PNG patterns written by the
// encoder threads, --first-frame pieces of one sequence and their progress on a terminal.
// Videos are in sequence_video_test.cpp, runs stopped by signals in sequence_signals_test.cpp.
#include "sequence_fixture.hpp"

namespace {

using namespace sequence_tests;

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

// On a terminal, progress counts frames within the range: a piece of 6 frames from frame 30
// shows "frame 6/6", never an absolute frame number.
TEST_F(Sequence, ProgressCountsWithinTheRange) {
    const auto [status, seen] =
        runOnTerminal(command({"--first-frame", "30", "--frames", "6", "--out", "f-%d.png"}),
                      {.cwd = work(), .log = work() / "stdout.log"}, 120.0);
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
