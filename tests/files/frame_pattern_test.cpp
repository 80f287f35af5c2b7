// The names of a run's files (files/frame_pattern): which --out values are valid and which are
// frame patterns, each frame's name as printf would write it, and the extensions.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "files/frame_pattern.hpp"

namespace files {
namespace {

struct Name {
    std::string out;
    bool valid, pattern;
};

TEST(FramePattern, OneIntegerConversionMakesAPattern) {
    const Name names[] = {
        {"shot.png", true, false},  {"100%%.png", true, false},
        {"%d%d.png", false, false}, {"frame-%04d.png", true, true},
        {"%i.png", true, true},     {"%%%u%%.png", true, true},
        {"", false, false},         {"%s.png", false, false},
    };
    for (const Name& n : names) {
        EXPECT_EQ(isValidOutput(n.out), n.valid) << '"' << n.out << '"';
        EXPECT_EQ(isFramePattern(n.out), n.pattern) << '"' << n.out << '"';
    }
}

struct Expansion {
    std::string out;
    uint32_t frame;
    std::string path;
};

TEST(FramePattern, EachFrameIsNamedAsPrintfWould) {
    const Expansion expansions[] = {
        {"shot.png", 5, "shot.png"},
        {"100%%.png", 5, "100%.png"},
        {"frame-%04d.png", 7, "frame-0007.png"},
        {"frame-%04d.png", 123456, "frame-123456.png"},
        {"f%d.png", 0, "f0.png"},
        {"f%d.png", 4294967295u, "f4294967295.png"},
        {"f%4d.png", 42, "f  42.png"},
        {"f%-4d.png", 42, "f42  .png"},
        {"f%.3u.png", 42, "f042.png"},
        {"%%%03i%%", 9, "%009%"},
        {"dir/%02d/x.png", 3, "dir/03/x.png"},
    };
    for (const Expansion& e : expansions)
        EXPECT_EQ(framePath(e.out, e.frame), e.path) << '"' << e.out << "\" frame " << e.frame;
}

TEST(FramePattern, ExtensionsInAnyCase) {
    EXPECT_EQ(outputExtension("dir.d/Shot.PNG"), "png");
    EXPECT_EQ(outputExtension("dir.d/shot"), "");
    EXPECT_TRUE(isVideoPath("clip.WebM"));
    EXPECT_FALSE(isVideoPath("clip.png"));
}

}  // namespace
}  // namespace files
