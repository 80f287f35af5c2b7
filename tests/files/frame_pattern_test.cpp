// The names of a run's files (files/frame_pattern): which --out values are frame patterns, and
// each frame's name as printf would write it.
#include <gtest/gtest.h>

#include "files/frame_pattern.hpp"

namespace files {
namespace {

TEST(FramePattern, RecognisesAndExpandsOneConversion) {
    EXPECT_FALSE(isFramePattern("shot.png"));
    EXPECT_FALSE(isFramePattern("100%%.png"));
    EXPECT_FALSE(isFramePattern("%d%d.png"));
    EXPECT_TRUE(isFramePattern("frame-%04d.png"));
    EXPECT_TRUE(isFramePattern("%i.png"));
    EXPECT_TRUE(isFramePattern("%%%u%%.png"));

    EXPECT_EQ(framePath("shot.png", 5), "shot.png");
    EXPECT_EQ(framePath("100%%.png", 5), "100%.png");
    EXPECT_EQ(framePath("frame-%04d.png", 7), "frame-0007.png");
    EXPECT_EQ(framePath("frame-%04d.png", 123456), "frame-123456.png");
    EXPECT_EQ(framePath("f%d.png", 0), "f0.png");
    EXPECT_EQ(framePath("f%d.png", 4294967295u), "f4294967295.png");
    EXPECT_EQ(framePath("f%4d.png", 42), "f  42.png");
    EXPECT_EQ(framePath("f%-4d.png", 42), "f42  .png");
    EXPECT_EQ(framePath("f%.3u.png", 42), "f042.png");
    EXPECT_EQ(framePath("%%%03i%%", 9), "%009%");
    EXPECT_EQ(framePath("dir/%02d/x.png", 3), "dir/03/x.png");
}

TEST(FramePattern, ValidOutputsAndVideoNames) {
    EXPECT_TRUE(isValidOutput("shot.png"));
    EXPECT_TRUE(isValidOutput("f-%04d.png"));
    EXPECT_FALSE(isValidOutput(""));
    EXPECT_FALSE(isValidOutput("%d%d.png"));
    EXPECT_FALSE(isValidOutput("%s.png"));
    EXPECT_EQ(outputExtension("dir.d/Shot.PNG"), "png");
    EXPECT_EQ(outputExtension("dir.d/shot"), "");
    EXPECT_TRUE(isVideoPath("clip.WebM"));
    EXPECT_FALSE(isVideoPath("clip.png"));
}

}  // namespace
}  // namespace files
