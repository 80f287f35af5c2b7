// The host's sky end to end (engine/render/passes/host_sky_frames): on lavapipe, a CPU device,
// the host draws the sky; given a --shader-dir whose skybox.frag compiles to other SPIR-V (the
// same picture, written another way), the device draws it. Both pictures of each view agree
// within the golden tolerance and by at most two levels of a channel: at each size's level of
// detail (1280x720 magnifies level 0; 320x180 blends levels 1 and 2), looking along a cube edge
// and at a corner, through narrow and wide fields of view, the camera turning.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "headless_run.hpp"
#include "support/image_compare.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
namespace t = crystals::test;

namespace {

struct View {
    std::string name, size;
    std::vector<std::string> args;
};

void PrintTo(const View& v, std::ostream* os) {
    *os << v.name;
}

class HostSkyFrames : public testing::TestWithParam<View> {};

TEST_P(HostSkyFrames, MatchTheDevicesSky) {
    const View& v = GetParam();
    const t::TempDir dir;
    const fs::path shaders = t::deviceSkyShaders(dir.path(), CRYSTALS_SHADER_DIR);
    std::vector<std::string> args = v.args;
    args.insert(args.end(), {"-l", "0"});
    const auto host = t::runHeadless(dir.path(), "host", v.size, args);
    ASSERT_EQ(host.status, 0) << host.log;
    args.insert(args.end(), {"--shader-dir", shaders.string()});
    const auto device = t::runHeadless(dir.path(), "device", v.size, args);
    ASSERT_EQ(device.status, 0) << device.log;
    for (const auto* run : {&host, &device})
        EXPECT_EQ(run->log.find("[warning]"), std::string::npos) << run->log;
    if (t::testGpu() == "llvmpipe") {
        EXPECT_NE(host.log.find("sky: drawn by the host"), std::string::npos) << host.log;
        EXPECT_EQ(device.log.find("sky: drawn by the host"), std::string::npos) << device.log;
        EXPECT_NE(device.log.find("sky: drawn by the device"), std::string::npos) << device.log;
    }
    const t::Image h = t::loadPng(host.out), d = t::loadPng(device.out);
    const auto result = t::compareImages(h, d, t::kGoldenTolerance);
    EXPECT_TRUE(result.passed) << v.name << ": " << result.summary;
    EXPECT_LE(result.maxDiff, 2.0) << v.name << ": " << result.summary;
}

INSTANTIATE_TEST_SUITE_P(
    Views, HostSkyFrames,
    testing::Values(View{"default", "1280x720", {}}, View{"small", "320x180", {}},
                    View{"edge", "640x360", {"--camera", "0,0,0:1,0.02,1"}},
                    View{"corner", "640x360", {"--camera", "0,0,0:0.7,0.7,0.7"}},
                    View{"narrow", "640x360", {"--fov", "15", "--camera", "0,0,0:-1,-0.99,0.3"}},
                    View{"wide", "400x300", {"--fov", "150", "--camera", "0,0,0:0,-1,0.01"}},
                    View{"turning", "320x180", {"--turn", "40:25", "--frames", "6"}}),
    [](const testing::TestParamInfo<View>& info) { return info.param.name; });

}  // namespace
