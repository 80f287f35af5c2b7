// The sky cache end to end (render/passes/sky_cache): the frames of one run, whose sky is drawn
// once and then copied into each frame, are the frames that runs of one frame each draw, sky and
// crystals together, while the crystals move. Both where the host draws the sky (lavapipe, a CPU
// device: render/passes/host_sky_frames) and where the device does (a --shader-dir skybox.frag
// of other SPIR-V).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "headless_run.hpp"
#include "support/image_compare.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"
#include "support/text_search.hpp"

namespace fs = std::filesystem;
namespace t = crystals::test;

namespace {

using t::occurrences;

// The crystals translated, scaled and turned from frame 0 on, seen by a camera turned from
// the default, so that the cached sky is not the default view's.
const std::vector<std::string> kScene = {
    "--events", "F@0,G@1,H@2", "--camera", "2,1,6:-0.3,-0.15,-1", "--size", "320x180"};

struct Result {
    int status;
    std::string log;
};

Result render(const fs::path& dir, const std::string& name, std::vector<std::string> args) {
    std::vector<std::string> command = {CRYSTALS_BIN, "--headless", "--validate", "-l",
                                        "0",          "--gpu",      t::testGpu()};
    command.insert(command.end(), kScene.begin(), kScene.end());
    command.insert(command.end(), args.begin(), args.end());
    const fs::path log = dir / (name + ".log");
    const int status = t::run(command, {.cwd = dir, .log = log});
    return {status, t::readFile(log)};
}

struct Case {
    std::string effects;
    bool deviceSky;
};

void PrintTo(const Case& c, std::ostream* os) {
    *os << c.effects << (c.deviceSky ? ", the device's sky" : "");
}

class SkyCacheFrames : public testing::TestWithParam<Case> {};

TEST_P(SkyCacheFrames, MatchFramesRenderedAlone) {
    const t::TempDir dir;
    const std::string effects = GetParam().effects;
    std::vector<std::string> sky;
    if (GetParam().deviceSky)
        sky = {"--shader-dir", t::deviceSkyShaders(dir.path(), CRYSTALS_SHADER_DIR).string()};
    auto with = [&](std::vector<std::string> args) {
        args.insert(args.end(), sky.begin(), sky.end());
        return args;
    };
    const Result sequence =
        render(dir.path(), "sequence",
               with({"--effects", effects, "--frames", "5", "--out", "seq-%d.png"}));
    ASSERT_EQ(sequence.status, 0) << sequence.log;
    EXPECT_EQ(sequence.log.find("[warning]"), std::string::npos) << sequence.log;
    // Drawn with the crystals at frame 0, then into the cache once, at frame 1.
    EXPECT_EQ(occurrences(sequence.log, "sky: drawn into its cache at frame 1,"), 1u)
        << sequence.log;
    EXPECT_EQ(occurrences(sequence.log, "sky: drawn into its cache"), 1u) << sequence.log;
    if (t::testGpu() == "llvmpipe") {
        const char* drawer =
            GetParam().deviceSky ? "sky: drawn by the device" : "sky: drawn by the host";
        EXPECT_NE(sequence.log.find(drawer), std::string::npos) << sequence.log;
    }

    for (int frame : {1, 2, 4}) {
        const std::string name = "alone-" + std::to_string(frame);
        const Result alone =
            render(dir.path(), name,
                   with({"--effects", effects, "--first-frame", std::to_string(frame), "--frames",
                         "1", "--out", "alone-%d.png"}));
        ASSERT_EQ(alone.status, 0) << alone.log;
        EXPECT_EQ(alone.log.find("sky: drawn into its cache"), std::string::npos) << alone.log;
        const t::Image a = t::loadPng(dir.path() / (name + ".png"));
        const t::Image s = t::loadPng(dir.path() / ("seq-" + std::to_string(frame) + ".png"));
        ASSERT_EQ(a.width, s.width);
        ASSERT_EQ(a.height, s.height);
        EXPECT_TRUE(a.rgba == s.rgba)
            << "frame " << frame << " of one run differs from it "
            << "rendered alone: " << t::compareImages(s, a, t::kGoldenTolerance).summary;
    }
}

INSTANTIATE_TEST_SUITE_P(Effects, SkyCacheFrames,
                         testing::Values(Case{"none", false}, Case{"blur", false},
                                         Case{"none", true}, Case{"blur", true}));

}  // namespace
