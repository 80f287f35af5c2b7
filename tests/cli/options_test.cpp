// The command line: each option's accepted forms, and the message of each error, which must name
// the option and what it expected.
#include <gtest/gtest.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "cli/frame_pattern.hpp"
#include "cli/options.hpp"
#include "render/programs/builtin_effects.hpp"

namespace crystals {
namespace {

Options parse(std::initializer_list<const char*> args) {
    const std::vector<const char*> list(args);
    return parseOptions(list);
}

// The UsageError message, or a test failure when the arguments were accepted.
std::string errorOf(std::initializer_list<const char*> args) {
    const std::vector<const char*> list(args);
    try {
        parseOptions(list);
    } catch (const UsageError& e) {
        return e.what();
    }
    ADD_FAILURE() << "accepted: " << ::testing::PrintToString(list);
    return {};
}

#define EXPECT_CONTAINS(text, part)                            \
    EXPECT_NE(std::string(text).find(part), std::string::npos) \
        << "\"" << (text) << "\" lacks \"" << (part) << "\""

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

// mp4 and webm need an even size: a usage error at once, naming both options.
TEST(Options, AnOddSizeForAVideo) {
    EXPECT_EQ(errorOf({"--headless", "--size", "321x180", "--out", "odd.mp4"}),
              "--size 321x180 with --out odd.mp4: mp4 video needs an even width and height");
    EXPECT_EQ(errorOf({"--headless", "--size", "320x181", "--out", "odd.webm"}),
              "--size 320x181 with --out odd.webm: webm video needs an even width and height");
    EXPECT_EQ(parse({"--headless", "--size", "321x181", "--out", "odd.gif"}).width, 321u);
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

TEST(Options, FramePattern) {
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

TEST(Options, Events) {
    const Options o = parse({"--events", "F@0,g@12,H@30"});
    ASSERT_EQ(o.events.size(), 3u);
    EXPECT_EQ(o.events[0].key, 'F');
    EXPECT_EQ(o.events[0].frame, 0u);
    EXPECT_EQ(o.events[1].key, 'G');
    EXPECT_EQ(o.events[1].frame, 12u);
    EXPECT_EQ(o.events[2].key, 'H');
    EXPECT_EQ(o.events[2].frame, 30u);
    // Sorted by frame, stably; repeated keys are kept (the animation ignores a retrigger).
    const Options s = parse({"--events=h@9, F@3,G@3,f@3"});
    ASSERT_EQ(s.events.size(), 4u);
    EXPECT_EQ(s.events[0].key, 'F');
    EXPECT_EQ(s.events[1].key, 'G');
    EXPECT_EQ(s.events[2].key, 'F');
    EXPECT_EQ(s.events[3].key, 'H');
    EXPECT_EQ(s.events[3].frame, 9u);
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

TEST(Options, Effects) {
    using Kind = EffectEntry::Kind;
    EXPECT_EQ(parse({"--effects", "blur"}).effects, std::vector<std::string>{"blur"});
    EXPECT_EQ(parse({"--effects=invert,blur,invert,copy"}).effects,
              (std::vector<std::string>{"invert", "blur", "invert", "copy"}));
    EXPECT_TRUE(parse({"--effects", "blur", "--effects", "none"}).effects.empty());
    EXPECT_TRUE(parse({"--effects", "blur", "--effects", "none"}).chain.empty());
    // Names are checked at load time (the --assets archive may hold more): any name is parsed.
    EXPECT_EQ(parse({"--effects", "blur,sepia"}).chain,
              (std::vector<EffectEntry>{{Kind::Named, "blur"}, {Kind::Named, "sepia"}}));
    EXPECT_CONTAINS(errorOf({"--effects", "blur,none"}), "--effects: \"none\" must stand alone");
    const std::string empty = errorOf({"--effects", "blur,"});
    EXPECT_CONTAINS(empty, "--effects: bad effect name \"\"");
    for (const char* name : builtinEffectNames()) EXPECT_CONTAINS(empty, name);
    EXPECT_CONTAINS(errorOf({"--effects", "a b"}), "bad effect name \"a b\"");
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

TEST(Options, ShaderDir) {
    EXPECT_FALSE(parse({}).shaderDir);
    EXPECT_EQ(parse({"--shader-dir", "shaders"}).shaderDir, std::optional<std::string>("shaders"));
    EXPECT_CONTAINS(errorOf({"--shader-dir="}), "--shader-dir: expected");
}

TEST(Options, EffectNames) {
    const auto names = builtinEffectNames();
    ASSERT_EQ(names.size(), 3u);
    EXPECT_STREQ(names[0], "copy");
    EXPECT_STREQ(names[1], "invert");
    EXPECT_STREQ(names[2], "blur");
}

// --turn DX:DY: a drag's pixels, each frame; headless only.
TEST(Options, Turn) {
    EXPECT_FALSE(parse({"--headless"}).turn);
    EXPECT_EQ(*parse({"--headless", "--turn", "3:1"}).turn, glm::ivec2(3, 1));
    EXPECT_EQ(*parse({"--benchmark", "--turn=-40:0"}).turn, glm::ivec2(-40, 0));
    for (const char* bad : {"3", "3:", "a:1", "1:2:3", "70000:0"})
        EXPECT_CONTAINS(errorOf({"--headless", "--turn", bad}), "--turn: expected DX:DY");
    EXPECT_CONTAINS(errorOf({"--turn", "3:1"}), "--turn: for --headless and --benchmark runs");
}

TEST(Options, Camera) {
    const Options o = parse({"--camera", "-1.5,1.3,-0.81:0.7,-0.5,0.5"});
    ASSERT_TRUE(o.camera);
    EXPECT_EQ(o.camera->position, glm::vec3(-1.5f, 1.3f, -0.81f));
    EXPECT_EQ(o.camera->direction, glm::vec3(0.7f, -0.5f, 0.5f));
    EXPECT_EQ(parse({"--camera=0,0,5:0,0,-1"}).camera->position, glm::vec3(0, 0, 5));
    for (const char* bad :
         {"0,0,0:0,0,0", "1,2:0,0,1", "1,2,3", "1,2,3:4,5,6:7,8,9", "1,2,3:0,0,inf",
          "nan,0,0:1,0,0", "a,b,c:1,0,0", "1,2,3:1,0,", "1,2,3,4:1,0,0", "1e39,0,0:1,0,0"}) {
        const std::string e = errorOf({"--camera", bad});
        EXPECT_CONTAINS(e, "--camera: expected X,Y,Z:DX,DY,DZ");
        EXPECT_CONTAINS(e, bad);
    }
    // Directions too short to normalise are refused, not turned into NaN.
    for (const char* tiny : {"0,0,5:1e-30,0,0", "0,0,5:0,-1e-7,0"}) {
        const std::string e = errorOf({"--camera", tiny});
        EXPECT_CONTAINS(e, "--camera: expected a direction DX,DY,DZ of length at least 1e-6");
        EXPECT_CONTAINS(e, tiny);
    }
    EXPECT_TRUE(parse({"--camera", "0,3,0:0,-1,0"}).camera);
    // The camera's sphere: radius 9, as the window's moves keep it.
    EXPECT_TRUE(parse({"--camera", "9,0,0:-1,0,0"}).camera);
    EXPECT_TRUE(parse({"--camera", "0,-5.196,5.196:0,1,-1"}).camera);
    for (const char* outside : {"9.01,0,0:-1,0,0", "6,6,6:1,0,0", "0,0,-1e30:0,0,1"}) {
        const std::string e = errorOf({"--camera", outside});
        EXPECT_CONTAINS(e, "--camera: expected a position X,Y,Z at most 9 from the origin");
        EXPECT_CONTAINS(e, outside);
    }
}

TEST(Options, Fov) {
    EXPECT_FLOAT_EQ(parse({}).fovDegrees, 58.3f);
    EXPECT_FLOAT_EQ(parse({"--fov", "45"}).fovDegrees, 45.0f);
    EXPECT_FLOAT_EQ(parse({"--fov=179.5"}).fovDegrees, 179.5f);
    for (const char* bad : {"0", "180", "-10", "200", "abc", "nan", "inf", "45deg", ""}) {
        const std::string e = errorOf({"--fov", bad});
        EXPECT_CONTAINS(e, "--fov: expected degrees in (0, 180)");
        EXPECT_CONTAINS(e, std::string("got \"") + bad + "\"");
    }
}

TEST(Options, Msaa) {
    EXPECT_EQ(parse({"--msaa", "0"}).msaa, 1u);
    EXPECT_EQ(parse({"--msaa", "1"}).msaa, 1u);
    EXPECT_EQ(parse({"--msaa", "4"}).msaa, 4u);
    EXPECT_EQ(parse({"-a", "8"}).msaa, 8u);
    EXPECT_EQ(parse({"-a", "64"}).msaa, 64u);
    EXPECT_EQ(parse({"--msaa=2"}).msaa, 2u);
    for (const char* bad : {"3", "6", "65", "128", "-1", "x"}) {
        const std::string e = errorOf({"--msaa", bad});
        EXPECT_CONTAINS(e, "--msaa: expected a sample count 0..64");
        EXPECT_CONTAINS(e, "power of two");
        EXPECT_CONTAINS(e, bad);
    }
    EXPECT_CONTAINS(errorOf({"-a", "12"}), "-a: expected a sample count 0..64");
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
