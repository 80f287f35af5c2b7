// The pure side of progress (app/headless/progress_line.hpp): the text of the lines for logs and of
// the terminal's line, the rate and time left (kept frames excluded), and when a line is due, by
// frames and by seconds into the run, fed as values (no clock).
#include <gtest/gtest.h>

#include <vector>

#include "app/headless/progress_line.hpp"

namespace crystals {
namespace {

ProgressCounts at(uint32_t done, uint32_t total, double seconds, size_t encoding = 0,
                  uint32_t kept = 0) {
    return {.done = done,
            .total = total,
            .kept = kept,
            .encoding = encoding,
            .elapsedSeconds = seconds};
}

TEST(ProgressLine, LogLineIsKeyValueAfterTheWordProgress) {
    EXPECT_EQ(progressLogLine(at(45, 600, 3.75, 2), ProgressState::Running),
              "progress frames=45/600 fps=12.00 elapsed_s=3.8 left_s=46.4 encoding=2 kept=0 "
              "state=running");
    EXPECT_EQ(progressLogLine(at(600, 600, 50.0), ProgressState::Done),
              "progress frames=600/600 fps=12.00 elapsed_s=50.0 left_s=0.0 encoding=0 kept=0 "
              "state=done");
    EXPECT_EQ(progressLogLine(at(7, 600, 2.0, 3), ProgressState::Stopped),
              "progress frames=7/600 fps=3.50 elapsed_s=2.0 left_s=170.3 encoding=3 kept=0 "
              "state=stopped");
}

TEST(ProgressLine, KeptFramesCountAsDoneButNotInTheRate) {
    // 100 frames passed, 80 of them kept: 20 drawn in 4 s, 5 frames/s, 500 left.
    const ProgressCounts c = at(100, 600, 4.0, 0, 80);
    EXPECT_DOUBLE_EQ(framesPerSecond(c), 5.0);
    EXPECT_DOUBLE_EQ(*secondsLeft(c), 100.0);
    EXPECT_EQ(progressLogLine(c, ProgressState::Running),
              "progress frames=100/600 fps=5.00 elapsed_s=4.0 left_s=100.0 encoding=0 kept=80 "
              "state=running");
}

TEST(ProgressLine, TimeLeftIsUnknownUntilAFrameIsDrawn) {
    EXPECT_FALSE(secondsLeft(at(0, 10, 0.0)));
    EXPECT_FALSE(secondsLeft(at(5, 10, 1.0, 0, 5)));  // only kept frames so far
    EXPECT_EQ(progressLogLine(at(5, 10, 1.0, 0, 5), ProgressState::Running),
              "progress frames=5/10 fps=0.00 elapsed_s=1.0 left_s=unknown encoding=0 kept=5 "
              "state=running");
}

TEST(ProgressLine, TerminalLineIsTheOneBefore) {
    EXPECT_EQ(progressTerminalLine(at(45, 600, 3.75)), "frame 45/600  12.0 frames/s  46.2 s left");
    EXPECT_EQ(progressTerminalLine(at(45, 600, 3.75, 2)),
              "frame 45/600  12.0 frames/s  46.4 s left  2 encoding");
    EXPECT_EQ(progressTerminalLine(at(0, 6, 0.0)), "frame 0/6  0.0 frames/s  0.0 s left");
}

// The frames done at which a line is due, over a run of `total` frames at `fps`.
std::vector<uint32_t> linesOver(ProgressPeriod period, uint32_t total, double fps) {
    ProgressSchedule schedule(period);
    std::vector<uint32_t> due;
    for (uint32_t done = 1; done <= total; ++done)
        if (schedule.due(at(done, total, done / fps))) due.push_back(done);
    return due;
}

TEST(ProgressSchedule, ByFramesEveryNthButNotTheLast) {
    const ProgressPeriod five{.unit = ProgressPeriod::Unit::Frames, .frames = 5};
    EXPECT_EQ(linesOver(five, 12, 10.0), (std::vector<uint32_t>{5, 10}));
    EXPECT_EQ(linesOver(five, 10, 10.0), (std::vector<uint32_t>{5}));
    EXPECT_TRUE(linesOver(five, 4, 10.0).empty());
    const ProgressPeriod one{.unit = ProgressPeriod::Unit::Frames, .frames = 1};
    EXPECT_EQ(linesOver(one, 4, 10.0), (std::vector<uint32_t>{1, 2, 3}));
}

TEST(ProgressSchedule, ByFramesOnceAtTheSameCount) {
    ProgressSchedule schedule({.unit = ProgressPeriod::Unit::Frames, .frames = 2});
    EXPECT_TRUE(schedule.due(at(2, 10, 1.0)));
    EXPECT_FALSE(schedule.due(at(2, 10, 5.0)));  // the encoders' wait: no new frame
    EXPECT_FALSE(schedule.due(at(3, 10, 6.0)));
    EXPECT_TRUE(schedule.due(at(4, 10, 7.0)));
}

TEST(ProgressSchedule, ByFramesAtTheLargestPeriod) {
    ProgressSchedule schedule({.unit = ProgressPeriod::Unit::Frames, .frames = 4294967295u});
    EXPECT_FALSE(schedule.due(at(1, 4294967295u, 1.0)));
    EXPECT_FALSE(schedule.due(at(4294967294u, 4294967295u, 1.0)));
}

TEST(ProgressSchedule, BySecondsAtEachMultipleOfThePeriod) {
    const ProgressPeriod two{.unit = ProgressPeriod::Unit::Seconds, .seconds = 2.0};
    // 4 frames/s: 2 s at frame 8, 4 s at 16, 6 s at 24.
    EXPECT_EQ(linesOver(two, 25, 4.0), (std::vector<uint32_t>{8, 16, 24}));
    ProgressSchedule schedule(two);
    EXPECT_FALSE(schedule.due(at(1, 100, 1.9)));
    EXPECT_TRUE(schedule.due(at(2, 100, 2.1)));
    EXPECT_FALSE(schedule.due(at(3, 100, 3.9)));
    // A frame of 5 s: one line, the next at the multiple after it, not 2 s after it.
    EXPECT_TRUE(schedule.due(at(4, 100, 9.0)));
    EXPECT_FALSE(schedule.due(at(5, 100, 9.9)));
    EXPECT_TRUE(schedule.due(at(6, 100, 10.0)));
    // By time, lines go on while the encoders finish after the last frame.
    EXPECT_TRUE(schedule.due(at(100, 100, 12.5, 3)));
}

}  // namespace
}  // namespace crystals
