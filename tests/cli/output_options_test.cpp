// The command line's options for what a run writes: --size, --frames (an odd size for a video),
// --out and its target, and the window's refusal of --out and --frames.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/options.hpp"
#include "support/expect_contains.hpp"
#include "support/parse_options.hpp"

namespace crystals {
namespace {

using test::errorOf;
using test::parse;

TEST(Options, Size) {
    const Options o = parse({"--size", "640x480"});
    EXPECT_EQ(o.width, 640u);
    EXPECT_EQ(o.height, 480u);
    EXPECT_EQ(parse({"--size=1x65536"}).height, 65536u);
    EXPECT_EQ(errorOf({"--size", "0x0"}),
              "--size: expected WIDTHxHEIGHT with each 1..65536, got \"0x0\"");
    for (const char* bad : {"65537x10", "10x0", "640", "640x", "x480", "-640x480", "64 0x480",
                            "640x480x2", "axb", "99999999999999999999x1"}) {
        const std::string e = errorOf({"--size", bad});
        EXPECT_CONTAINS(e, "--size: expected WIDTHxHEIGHT with each 1..65536");
        EXPECT_CONTAINS(e, bad);
    }
}

TEST(Options, Frames) {
    EXPECT_EQ(parse({"--frames", "1"}).frames, 1u);
    EXPECT_EQ(parse({"--frames", "4294967295"}).frames, 4294967295u);
    EXPECT_EQ(errorOf({"--frames", "0"}), "--frames: expected an integer >= 1, got \"0\"");
    EXPECT_CONTAINS(errorOf({"--frames", "-3"}), "--frames: expected an integer >= 1");
    EXPECT_CONTAINS(errorOf({"--frames", "4294967296"}), "--frames: expected an integer >= 1");
    EXPECT_CONTAINS(errorOf({"--frames", "2.5"}), "--frames: expected an integer >= 1");
    EXPECT_CONTAINS(errorOf({"--frames="}), "--frames: expected an integer >= 1, got \"\"");
}

TEST(Options, Out) {
    EXPECT_EQ(parse({"--headless", "--out", "shot.png"}).out->path, "shot.png");
    EXPECT_EQ(parse({"--out=frames/frame-%04d.png"}).out->path, "frames/frame-%04d.png");
    EXPECT_EQ(parse({"--out", "100%%-%d.png"}).out->path, "100%%-%d.png");
    // Not a pattern: %% is the literal % it stands for, in the file written as in a pattern's.
    EXPECT_EQ(parse({"--headless", "--out", "f-%%.png"}).out->path, "f-%.png");
    EXPECT_EQ(parse({"--headless", "--out", "100%%.mp4"}).out->path, "100%.mp4");
    for (const char* bad : {"a%s.png", "%d-%d.png", "frame%.png", "x%", "%ld.png", "%f.png", ""}) {
        const std::string e = errorOf({"--out", bad});
        EXPECT_CONTAINS(e, "--out: expected a PNG path, or a pattern with exactly one integer");
        EXPECT_CONTAINS(e, std::string("got \"") + bad + "\"");
    }
}

// --out is parsed once into the kind of output every user switches on.
TEST(Options, OutTarget) {
    EXPECT_EQ(parse({}).output().kind, OutputKind::PngFile);
    EXPECT_EQ(parse({"--headless", "--out", "a.Png"}).out->kind, OutputKind::PngFile);
    EXPECT_EQ(parse({"--out", "f-%04d.PNG"}).out->kind, OutputKind::PngPattern);
    const Options video = parse({"--headless", "--out", "anim.WebM"});
    EXPECT_EQ(video.out->kind, OutputKind::Video);
    EXPECT_EQ(video.out->container, VideoContainer::Webm);
    EXPECT_EQ(parse({"--headless", "--out", "a.gif"}).out->container, VideoContainer::Gif);
    const Options dash = parse({"--headless", "--out", "-"});
    EXPECT_EQ(dash.out->kind, OutputKind::StandardOutput);
    const Options fd = parse({"--headless", "--out", "/dev/fd/3"});
    EXPECT_EQ(fd.out->kind, OutputKind::Descriptor);
    EXPECT_EQ(parse({"--headless", "--out", "/dev/null"}).out->kind, OutputKind::PngFile);
    EXPECT_CONTAINS(errorOf({"--headless", "--out", "a.jpg"}), "got \"a.jpg\"");
    EXPECT_CONTAINS(errorOf({"--headless", "--out", "f-%d.gif"}), "a pattern ending in .png");
    EXPECT_CONTAINS(errorOf({"--benchmark", "--out", "b.png"}), "--benchmark takes no --out");
}

}  // namespace
}  // namespace crystals
