// The program under one emulated device (CRYSTALS_DEVICE_PROFILE, set by ctest per profile):
// golden renders, effects, MSAA, the overlay, a sequence, and the window on Xvfb through the
// swapchain, each under --validate with the validation layer above the profile layer. Every run
// must exit 0, name the profile's device, and log no validation message and no refusal of the
// layer ("device profile: ...").
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <vulkan/vulkan.h>

#include "../window/test_display.hpp"
#include "support/image_compare.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
namespace t = crystals::test;

namespace {

// The device name the profile gives (its last `name` line).
std::string profileName() {
    const char* path = std::getenv("CRYSTALS_DEVICE_PROFILE");
    if (!path) throw std::runtime_error("CRYSTALS_DEVICE_PROFILE is not set");
    std::ifstream in(path);
    std::string line, name;
    while (std::getline(in, line))
        if (line.rfind("name ", 0) == 0) name = line.substr(5, line.find('#') - 5);
    while (!name.empty() && name.back() == ' ') name.pop_back();
    if (name.empty()) throw std::runtime_error(std::string(path) + " has no name line");
    return name;
}

t::SpawnOptions profileEnv(const fs::path& dir) {
    t::SpawnOptions o;
    o.cwd = dir;
    o.log = dir / "run.log";
    // The implicit meta layer loads validation, then the profile layer nearer the driver:
    // validation judges what the profile layer tells it (the program's own --validate request
    // is then a duplicate).
    o.env = {{"XDG_DATA_HOME", CRYSTALS_PROFILE_LAYER_HOME},
             {"CRYSTALS_DEVICE_PROFILE_STACK", "1"}};
    // The pipeline cache in the test's own folder: runs in one folder share it (the window
    // test's second run reads the first's, through the layer's header translation).
    o.env["XDG_CACHE_HOME"] = dir.string();
    return o;
}

using crystals::test::readFile;

// The present modes the profile offers (its present-mode lines).
std::vector<int> profilePresentModes() {
    std::ifstream in(std::getenv("CRYSTALS_DEVICE_PROFILE"));
    std::vector<int> modes;
    for (std::string line; std::getline(in, line);)
        if (line.rfind("present-mode ", 0) == 0) modes.push_back(std::stoi(line.substr(13)));
    return modes;
}

// The log without the lines holding `allowed` (a documented fallback's warning).
std::string without(const std::string& log, const std::string& allowed) {
    if (allowed.empty()) return log;
    std::string out, line;
    std::istringstream in(log);
    while (std::getline(in, line))
        if (line.find(allowed) == std::string::npos) out += line + "\n";
    return out;
}

// Runs crystals with ARGS in DIR and checks that the run was clean on the emulated device
// (apart from the warning `allowed`, when given).
std::string runClean(const fs::path& dir, std::vector<std::string> args,
                     std::optional<std::string> display = std::nullopt,
                     const std::string& allowed = "") {
    std::vector<std::string> command = {CRYSTALS_BIN, "--validate", "--gpu", profileName()};
    command.insert(command.end(), args.begin(), args.end());
    t::SpawnOptions o = profileEnv(dir);
    if (display) o.env["DISPLAY"] = *display;
    const int status = t::run(command, o, 120);
    const std::string full = readFile(dir / "run.log");
    const std::string log = without(full, allowed);
    EXPECT_EQ(status, 0) << log;
    EXPECT_NE(log.find("device: " + profileName()), std::string::npos) << log;
    EXPECT_EQ(log.find("device profile: "), std::string::npos) << log;
    EXPECT_EQ(log.find("vulkan: "), std::string::npos) << "a validation message\n" << log;
    EXPECT_EQ(log.find("[warning]"), std::string::npos) << log;
    EXPECT_EQ(log.find("[error]"), std::string::npos) << log;
    return full;
}

void expectGolden(const fs::path& actualPath, const std::string& golden) {
    const t::Image actual = t::loadPng(actualPath);
    const t::Image expected = t::loadPng(fs::path(CRYSTALS_GOLDEN_DIR) / (golden + ".png"));
    const auto r = t::compareImages(actual, expected, t::kGoldenTolerance);
    if (!r.passed) t::writeFailureImages(actualPath.parent_path(), golden, actual, expected);
    EXPECT_TRUE(r.passed) << golden << ": " << r.summary;
}

struct Golden {
    std::string name;
    std::vector<std::string> args;
};
void PrintTo(const Golden& g, std::ostream* os) {
    *os << g.name;
}

class Goldens : public testing::TestWithParam<Golden> {};

// The same goldens as on lavapipe itself, within the one golden tolerance.
TEST_P(Goldens, MatchUnderTheProfile) {
    const t::TempDir dir;
    const Golden& g = GetParam();
    std::vector<std::string> args = {"--headless", "--size", "320x180", "--out", "out.png"};
    args.insert(args.end(), g.args.begin(), g.args.end());
    runClean(dir.path(), args);
    expectGolden(dir.path() / "out.png", g.name);
}

INSTANTIATE_TEST_SUITE_P(
    Profile, Goldens,
    testing::Values(Golden{"first_frame", {}},
                    Golden{"all_three", {"--events", "F@0,G@0,H@0", "--frames", "16"}},
                    Golden{"invert_blur", {"--effects", "invert,blur"}},
                    Golden{"msaa4", {"--msaa", "4"}}),
    [](const testing::TestParamInfo<Golden>& info) { return info.param.name; });

// The overlay names the device, so it is not the golden's picture: it must render cleanly.
TEST(Overlay, RendersUnderTheProfile) {
    const t::TempDir dir;
    runClean(dir.path(), {"--headless", "--overlay", "--size", "800x450", "--frames", "3",
                          "--effects", "invert,blur", "--out", "overlay.png"});
    EXPECT_EQ(t::loadPng(dir.path() / "overlay.png").width, 800u);
}

TEST(Sequence, WritesEveryFrame) {
    const t::TempDir dir;
    runClean(dir.path(), {"--headless", "--size", "160x90", "--frames", "6", "--events", "H@0",
                          "--out", "frame_%02d.png"});
    for (int i = 0; i < 6; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%02d.png", i);
        EXPECT_EQ(t::loadPng(dir.path() / name).width, 160u) << name;
    }
}

bool profileOffers(const std::string& extension) {
    std::ifstream in(std::getenv("CRYSTALS_DEVICE_PROFILE"));
    for (std::string line; std::getline(in, line);)
        if (line.rfind("extension " + extension + " ", 0) == 0) return true;
    return false;
}

// An effect sampling depthTexture under MSAA needs the depth resolve: where the profile lacks
// it, crystals refuses with the reason (the documented refusal), else it renders.
TEST(DepthTexture, UnderMsaaRendersOrIsRefusedWithTheReason) {
    const t::TempDir dir;
    const std::vector<std::string> args = {CRYSTALS_BIN,
                                           "--validate",
                                           "--gpu",
                                           profileName(),
                                           "--headless",
                                           "--size",
                                           "160x90",
                                           "--msaa",
                                           "4",
                                           "--effect",
                                           CRYSTALS_EFFECT_SHADERS "/depth.frag",
                                           "--out",
                                           "depth.png"};
    const int status = t::run(args, profileEnv(dir.path()), 120);
    const std::string log = readFile(dir.path() / "run.log");
    EXPECT_EQ(log.find("device profile: "), std::string::npos) << log;
    EXPECT_EQ(log.find("vulkan: "), std::string::npos) << log;
    if (profileOffers("VK_KHR_depth_stencil_resolve") &&
        profileOffers("VK_KHR_create_renderpass2")) {
        EXPECT_EQ(status, 0) << log;
        EXPECT_EQ(t::loadPng(dir.path() / "depth.png").width, 160u);
    } else {
        EXPECT_NE(status, 0) << log;
        EXPECT_NE(log.find("needs a depth resolve (Vulkan 1.2 or VK_KHR_depth_stencil_resolve), "
                           "which " +
                           profileName() + " does not offer"),
                  std::string::npos)
            << log;
        EXPECT_FALSE(fs::exists(dir.path() / "depth.png"));
    }
}

// The window through the swapchain: the profile's surface formats, image counts, present
// modes and extent (0xFFFFFFFF where the profile lets the window decide).
TEST(Window, PresentsThroughTheSwapchain) {
    const t::TestDisplay display;
    const t::TempDir dir;
    // A surface with FIFO alone: --vsync off takes it, with a warning (the documented fallback).
    const bool fifoOnly = profilePresentModes() == std::vector<int>{VK_PRESENT_MODE_FIFO_KHR};
    const std::string fallback = "--vsync off: the window offers neither MAILBOX nor IMMEDIATE";
    for (const std::string vsync : {"on", "off"}) {
        const std::string log = runClean(dir.path(),
                                         {"--present", "swapchain", "--vsync", vsync, "--size",
                                          "320x180", "--frames", "20", "--out", "shot.png"},
                                         display.name(), fallback);
        EXPECT_NE(log.find("presentation: swapchain"), std::string::npos) << log;
        EXPECT_EQ(log.find(fallback) != std::string::npos, fifoOnly && vsync == "off") << log;
        expectGolden(dir.path() / "shot.png", "first_frame");
    }
}

}  // namespace
