// More samplers than the device allows are refused before the driver sees them (lavapipe 22.3
// once took minutes over 100 and crashed over 5000). Under the Vulkan 1.1 minimum profile
// (maxPerStageDescriptorSamplers 16), so that the limit is the same whatever Mesa runs
// underneath: Mesa 25's lavapipe accepts more samplers than a 32 KiB source can declare.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
namespace t = crystals::test;

namespace {

TEST(SamplerLimit, MoreSamplersThanTheDeviceAllowsAreRefused) {
    const t::TempDir dir;
    std::string declarations, body;
    for (int i = 0; i < 24; ++i) {
        declarations += "uniform sampler2D s" + std::to_string(i) + ";\n";
        body += "    c += texture(s" + std::to_string(i) + ", TexCoords);\n";
    }
    const fs::path effect = dir.path() / "samplers.frag";
    std::ofstream(effect) << "#version 330 core\nin vec2 TexCoords;\nout vec4 FragColor;\n"
                          << declarations << "void main() {\n    vec4 c = vec4(0.0);\n"
                          << body << "    FragColor = c;\n}\n";
    t::SpawnOptions o;
    o.cwd = dir.path();
    o.log = dir.path() / "run.log";
    o.env = {
        {"XDG_DATA_HOME", CRYSTALS_PROFILE_LAYER_HOME},
        {"CRYSTALS_DEVICE_PROFILE_STACK", "1"},
        {"CRYSTALS_DEVICE_PROFILE", std::string(CRYSTALS_PROFILES) + "/vulkan_1_1_minimum.profile"},
        {"XDG_CACHE_HOME", (dir.path() / "cache").string()}};
    const int status =
        t::run({CRYSTALS_BIN, "--headless", "--validate", "--size", "64x36", "--effect",
                effect.string(), "--out", (dir.path() / "refused.png").string()},
               o);
    const std::string log = t::readFile(o.log);
    EXPECT_EQ(status, 1) << log;
    EXPECT_NE(log.find(effect.string() + ": 24 samplers, beyond the device's limit of 16 "
                                         "(maxPerStageDescriptorSamplers)"),
              std::string::npos)
        << log;
    EXPECT_FALSE(fs::exists(dir.path() / "refused.png"));
}

}  // namespace
