// The command line: each option's accepted forms, and the message of each error, which must name
// the option and what it expected.
#include <gtest/gtest.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "cli/options.hpp"
#include "support/expect_contains.hpp"
#include "support/parse_options.hpp"

namespace crystals {
namespace {

using test::errorOf;
using test::parse;

TEST(Options, Defaults) {
    const Options o = parse({});
    EXPECT_FALSE(o.help || o.version || o.listGpus || o.validate || o.headless || o.benchmark);
    EXPECT_EQ(o.width, 1280u);
    EXPECT_EQ(o.height, 720u);
    EXPECT_EQ(o.frameCount(), 1u);
    EXPECT_EQ(o.output().path, "crystals.png");
    EXPECT_TRUE(o.events.empty());
    EXPECT_TRUE(o.effects.empty());
    EXPECT_FALSE(o.camera);
    EXPECT_EQ(o.msaa, 1u);
    EXPECT_EQ(o.logLevel, 1);
    EXPECT_EQ(o.sensitivity, 100);
    EXPECT_TRUE(o.vsync);
    EXPECT_FALSE(o.fullscreen);
    EXPECT_FALSE(o.gpu);
    EXPECT_FALSE(o.assets);
    EXPECT_TRUE(o.pipelineCache);
}

TEST(Options, Flags) {
    const Options o = parse({"--headless", "--list-gpus", "--validate", "--benchmark", "--help",
                             "--version", "--fullscreen"});
    EXPECT_TRUE(o.headless && o.listGpus && o.validate && o.benchmark && o.help && o.version &&
                o.fullscreen);
    EXPECT_TRUE(parse({"-h"}).help);
    EXPECT_TRUE(parse({"-f"}).fullscreen);
    EXPECT_FALSE(parse({"--no-pipeline-cache"}).pipelineCache);
}

TEST(Options, FlagsTakeNoValue) {
    EXPECT_EQ(errorOf({"--headless=yes"}), "--headless: takes no value, got \"yes\"");
    EXPECT_CONTAINS(errorOf({"-fx"}), "unknown option \"-fx\"");
}

TEST(Options, UnknownAndStray) {
    EXPECT_CONTAINS(errorOf({"--bogus"}), "unknown option \"--bogus\"");
    EXPECT_CONTAINS(errorOf({"--bogus=3"}), "unknown option \"--bogus\"");
    EXPECT_CONTAINS(errorOf({"-x"}), "unknown option \"-x\"");
    EXPECT_CONTAINS(errorOf({"stray"}), "unexpected argument \"stray\"");
    EXPECT_CONTAINS(errorOf({"--headless", "extra.png"}), "unexpected argument \"extra.png\"");
    EXPECT_CONTAINS(errorOf({"-"}), "unexpected argument \"-\"");
    EXPECT_CONTAINS(errorOf({"--"}), "unexpected argument \"--\"");
}

TEST(Options, MissingValue) {
    EXPECT_EQ(errorOf({"--size"}), "--size: missing value (expected WxH)");
    EXPECT_EQ(errorOf({"--frames", "--headless"}), "--frames: missing value (expected N)");
    EXPECT_EQ(errorOf({"-a"}), "-a: missing value (expected N)");
    EXPECT_CONTAINS(errorOf({"--out"}), "--out: missing value");
}

TEST(Options, BothValueForms) {
    EXPECT_EQ(parse({"--frames", "7"}).frames, 7u);
    EXPECT_EQ(parse({"--frames=7"}).frames, 7u);
    EXPECT_EQ(parse({"-l", "3"}).logLevel, 3);
    EXPECT_EQ(parse({"-l3"}).logLevel, 3);
    EXPECT_EQ(parse({"-l=3"}).logLevel, 3);
    EXPECT_EQ(parse({"--log-level=4"}).logLevel, 4);
    // The last occurrence wins.
    EXPECT_EQ(parse({"--frames=7", "--frames", "9"}).frames, 9u);
}

// mp4 and webm need an even size: a usage error at once, naming both options.
TEST(Options, AnOddSizeForAVideo) {
    EXPECT_EQ(errorOf({"--headless", "--size", "321x180", "--out", "odd.mp4"}),
              "--size 321x180 with --out odd.mp4: mp4 video needs an even width and height");
    EXPECT_EQ(errorOf({"--headless", "--size", "320x181", "--out", "odd.webm"}),
              "--size 320x181 with --out odd.webm: webm video needs an even width and height");
    EXPECT_EQ(parse({"--headless", "--size", "321x181", "--out", "odd.gif"}).width, 321u);
}

// The window writes --out only with the frame it names: the last of --frames, or every frame of
// a pattern; headless renders one frame by default.
TEST(Options, OutAndFramesInTheWindow) {
    EXPECT_FALSE(parse({}).out);
    EXPECT_FALSE(parse({}).frames);
    const Options o = parse({"--frames", "60", "--out", "last.png"});
    EXPECT_EQ(o.out->path, "last.png");
    EXPECT_EQ(o.frames, 60u);
    EXPECT_TRUE(parse({"--out", "f-%03d.png"}).out);
    EXPECT_EQ(parse({"--headless", "--out", "a.png"}).frameCount(), 1u);
    EXPECT_CONTAINS(errorOf({"--out", "last.png"}), "--out: in the window the frame written is");
    EXPECT_CONTAINS(errorOf({"-f", "--out", "last.png"}), "add --frames");
}

TEST(Options, ScriptIsForTheWindow) {
    EXPECT_EQ(parse({"--script", "F@1"}).script.size(), 1u);
    for (const char* mode : {"--headless", "--benchmark"})
        EXPECT_CONTAINS(errorOf({mode, "--script", "F@1"}), "--script drives the window");
}

TEST(Options, EventErrorsNameTheItem) {
    for (const auto& [list, item] :
         std::vector<std::pair<const char*, const char*>>{{"F@0,X@3", "\"X@3\""},
                                                          {"F@0,G12", "\"G12\""},
                                                          {"F@-1", "\"F@-1\""},
                                                          {"F@", "\"F@\""},
                                                          {"FG@2", "\"FG@2\""},
                                                          {"F@0,,G@1", "\"\""},
                                                          {"F@1.5", "\"F@1.5\""},
                                                          {"", "\"\""}}) {
        const std::string e = errorOf({"--events", list});
        EXPECT_CONTAINS(e, std::string("--events: bad item ") + item);
        EXPECT_CONTAINS(e, "KEY@FRAME");
    }
}

TEST(Options, EffectFilesAndNamesMix) {
    using Kind = EffectEntry::Kind;
    const Options o = parse({"--effects", "blur", "--effect", "fx/sepia.frag", "--effects=invert",
                             "--effect", "wave.frag"});
    EXPECT_EQ(o.chain, (std::vector<EffectEntry>{{Kind::Named, "blur"},
                                                 {Kind::File, "fx/sepia.frag"},
                                                 {Kind::Named, "invert"},
                                                 {Kind::File, "wave.frag"}}));
    EXPECT_EQ(o.effects,
              (std::vector<std::string>{"blur", "fx/sepia.frag", "invert", "wave.frag"}));
    EXPECT_TRUE(parse({"--effect", "a.frag", "--effects", "none"}).chain.empty());
    EXPECT_CONTAINS(errorOf({"--effect"}), "--effect: missing value");
    EXPECT_CONTAINS(errorOf({"--effect="}), "--effect: expected");
}

TEST(Options, Gpu) {
    EXPECT_EQ(*parse({"--gpu", "1"}).gpu, "1");
    EXPECT_EQ(*parse({"--gpu=llvmpipe"}).gpu, "llvmpipe");
    EXPECT_CONTAINS(errorOf({"--gpu="}), "--gpu: expected a device index or a name");
}

TEST(Options, BenchmarkDefaultsToManyFrames) {
    EXPECT_EQ(parse({"--benchmark"}).frameCount(), crystals::kBenchmarkFrames);
    EXPECT_EQ(crystals::kBenchmarkFrames, 300u);
    EXPECT_EQ(parse({"--benchmark", "--frames", "7"}).frameCount(), 7u);
    EXPECT_EQ(parse({"--headless"}).frameCount(), 1u);
}

TEST(Options, ExportAssetsStandsAlone) {
    EXPECT_EQ(*parse({"--export-assets", "mod"}).exportAssets, "mod");
    EXPECT_CONTAINS(errorOf({"--export-assets="}), "--export-assets: expected a folder");
    for (const char* other : {"--headless", "--benchmark", "--list-gpus"})
        EXPECT_CONTAINS(errorOf({"--export-assets", "mod", other}),
                        std::string("it does not combine with ") + other);
    EXPECT_CONTAINS(errorOf({"--export-assets", "mod", "--out", "x.png"}), "with --out");
    EXPECT_CONTAINS(errorOf({"--export-assets", "mod", "--assets", "m.res"}), "with --assets");
}

TEST(Options, Assets) {
    EXPECT_EQ(*parse({"--assets", "data/assets.res"}).assets, "data/assets.res");
    EXPECT_CONTAINS(errorOf({"--assets="}), "--assets: expected the path of a RES archive");
}

TEST(Options, LogLevel) {
    for (int level = 0; level <= 5; ++level) {
        const std::string text = std::to_string(level);
        EXPECT_EQ(parse({"-l", text.c_str()}).logLevel, level);
    }
    EXPECT_EQ(errorOf({"-l", "6"}), "-l: expected an integer 0..5, got \"6\"");
    EXPECT_EQ(errorOf({"--log-level=-1"}), "--log-level: expected an integer 0..5, got \"-1\"");
}

TEST(Options, Sensitivity) {
    EXPECT_EQ(parse({"-s", "0"}).sensitivity, 0);
    EXPECT_EQ(parse({"-s", "55"}).sensitivity, 55);
    EXPECT_EQ(parse({"--sensitivity=100"}).sensitivity, 100);
    EXPECT_EQ(errorOf({"-s", "101"}), "-s: expected an integer 0..100, got \"101\"");
    EXPECT_CONTAINS(errorOf({"-s", "ten"}), "-s: expected an integer 0..100");
}

TEST(Options, Vsync) {
    EXPECT_FALSE(parse({"--vsync", "off"}).vsync);
    EXPECT_TRUE(parse({"--vsync=on"}).vsync);
    EXPECT_EQ(errorOf({"--vsync", "yes"}), "--vsync: expected on or off, got \"yes\"");
}

TEST(Options, NegativeNumberIsAValue) {
    // A value may start with a single '-' (a camera position), only "--x" counts as an option.
    EXPECT_TRUE(parse({"--camera", "-1,-2,-3:-1,0,0"}).camera);
}

TEST(Options, OverlayIsOffUnlessAsked) {
    EXPECT_FALSE(parse({"--headless"}).overlay);
    EXPECT_TRUE(parse({"--headless", "--overlay"}).overlay);
    EXPECT_TRUE(parse({"--overlay"}).overlay);
}

TEST(Options, UsageListsEveryOption) {
    const std::string usage = usageText();
    for (const char* part : {"--headless",
                             "--size WxH",
                             "--frames N",
                             "--out PATH",
                             "--events LIST",
                             "--effects LIST",
                             "--camera X,Y,Z:DX,DY,DZ",
                             "--fov DEG",
                             "--overlay",
                             "-a, --msaa N",
                             "--gpu INDEX|NAME",
                             "--list-gpus",
                             "--validate",
                             "--no-pipeline-cache",
                             "-l, --log-level N",
                             "--assets ARCHIVE",
                             "--benchmark",
                             "-h, --help",
                             "--version",
                             "-f, --fullscreen",
                             "-s, --sensitivity N",
                             "--vsync on|off",
                             "copy, invert, blur"}) {
        EXPECT_CONTAINS(usage, part);
    }
    EXPECT_EQ(usage.find("{effects}"), std::string::npos);
}

}  // namespace
}  // namespace crystals
