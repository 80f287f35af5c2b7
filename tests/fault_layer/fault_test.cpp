// crystals when the device fails under it: VK_LAYER_CRYSTALS_fault (fault_layer.cpp) makes one
// call return VK_ERROR_DEVICE_LOST or VK_ERROR_OUT_OF_DEVICE_MEMORY after N good calls, headless
// and in the window (on Xvfb), under --validate. Each run must end with exit 1 and an error
// naming the call and the VkResult, within the process helper's time-out (a hang fails the
// test), with no validation message on the way down and only complete PNGs in its folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "../window/test_display.hpp"
#include "support/image_compare.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
namespace t = crystals::test;

namespace {

struct Fault {
    std::string call, result;
    int after;
    // The fault comes after some frames were written (about 8 calls of vkQueueSubmit and
    // vkWaitForFences go to uploads first): at least one complete PNG must be there.
    bool midSequence = false;
};

std::string describe(const Fault& f) {
    return f.call + " -> " + f.result + " after " + std::to_string(f.after) + " calls";
}

void PrintTo(const Fault& f, std::ostream* os) {
    *os << describe(f);
}

t::SpawnOptions faultEnv(const fs::path& dir, const Fault& f) {
    t::SpawnOptions options;
    options.cwd = dir;
    options.env = {{"XDG_DATA_HOME", CRYSTALS_FAULT_LAYER_HOME},  // its implicit_layer.d
                   {"CRYSTALS_FAULT_LAYER", "1"},
                   {"CRYSTALS_FAULT_CALL", f.call},
                   {"CRYSTALS_FAULT_RESULT", f.result},
                   {"CRYSTALS_FAULT_AFTER", std::to_string(f.after)}};
    return options;
}

// The run ended as a failing device should end it, and left only complete pictures.
void expectCleanFailure(const t::Captured& run, const fs::path& dir, const Fault& f) {
    const std::string what = describe(f) + ":\n" + run.err;
    EXPECT_EQ(run.status, 1) << what;
    // The layer did fail the call: else the test proves nothing.
    EXPECT_NE(run.err.find("fault layer: " + f.call + " call"), std::string::npos) << what;
    // The engine's error names the call and the result.
    const size_t error = run.err.find("[error]");
    ASSERT_NE(error, std::string::npos) << what;
    const std::string errorLine = run.err.substr(error, run.err.find('\n', error) - error);
    EXPECT_NE(errorLine.find(f.call), std::string::npos) << what;
    EXPECT_NE(errorLine.find(f.result), std::string::npos) << what;
    EXPECT_EQ(run.err.find("vulkan: "), std::string::npos) << "a validation message\n" << what;
    EXPECT_EQ(run.err.find("validation reported"), std::string::npos) << what;
    int pictures = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        EXPECT_EQ(e.path().extension(), ".png") << "left behind: " << e.path() << "\n" << what;
        if (e.path().extension() != ".png") continue;
        const t::Image image = t::loadPng(e.path());  // throws when incomplete
        EXPECT_EQ(image.width, 96u) << e.path();
        ++pictures;
    }
    if (f.midSequence) {
        EXPECT_GT(pictures, 0) << what;
    }
}

class HeadlessFault : public testing::TestWithParam<Fault> {};

TEST_P(HeadlessFault, EndsWithTheCallAndResultNamed) {
    const t::TempDir dir;
    const Fault& f = GetParam();
    const t::Captured run =
        t::capture({CRYSTALS_BIN, "--headless", "--validate", "--gpu", "llvmpipe", "--size",
                    "96x54", "--frames", "8", "--out", "frame_%02d.png"},
                   faultEnv(dir.path(), f), 30);
    expectCleanFailure(run, dir.path(), f);
}

INSTANTIATE_TEST_SUITE_P(
    Calls, HeadlessFault,
    testing::Values(Fault{"vkQueueSubmit", "VK_ERROR_DEVICE_LOST", 0},
                    Fault{"vkQueueSubmit", "VK_ERROR_DEVICE_LOST", 4},
                    Fault{"vkQueueSubmit", "VK_ERROR_DEVICE_LOST", 12, true},
                    Fault{"vkWaitForFences", "VK_ERROR_DEVICE_LOST", 4},
                    Fault{"vkWaitForFences", "VK_ERROR_DEVICE_LOST", 13, true},
                    Fault{"vkAllocateMemory", "VK_ERROR_OUT_OF_DEVICE_MEMORY", 0},
                    // The third of three blocks at this size (buffers, the cube map, images).
                    Fault{"vkAllocateMemory", "VK_ERROR_OUT_OF_DEVICE_MEMORY", 2},
                    Fault{"vkQueueSubmit", "VK_ERROR_OUT_OF_DEVICE_MEMORY", 3}));

struct WindowFault {
    Fault fault;
    std::string present;
};

void PrintTo(const WindowFault& w, std::ostream* os) {
    *os << describe(w.fault) << ", --present " << w.present;
}

class WindowRunFault : public testing::TestWithParam<WindowFault> {};

TEST_P(WindowRunFault, EndsWithTheCallAndResultNamed) {
    const t::TestDisplay display;
    const t::TempDir dir;
    const WindowFault& w = GetParam();
    t::SpawnOptions options = faultEnv(dir.path(), w.fault);
    options.env["DISPLAY"] = display.name();
    const t::Captured run =
        t::capture({CRYSTALS_BIN, "--validate", "--gpu", "llvmpipe", "--present", w.present,
                    "--size", "96x54", "--frames", "30", "--out", "shot.png"},
                   options, 30);
    expectCleanFailure(run, dir.path(), w.fault);
}

INSTANTIATE_TEST_SUITE_P(
    Calls, WindowRunFault,
    testing::Values(WindowFault{{"vkAcquireNextImageKHR", "VK_ERROR_DEVICE_LOST", 3}, "swapchain"},
                    WindowFault{{"vkQueuePresentKHR", "VK_ERROR_DEVICE_LOST", 3}, "swapchain"},
                    WindowFault{{"vkQueueSubmit", "VK_ERROR_DEVICE_LOST", 5}, "swapchain"},
                    WindowFault{{"vkQueueSubmit", "VK_ERROR_DEVICE_LOST", 5}, "x11"},
                    WindowFault{{"vkWaitForFences", "VK_ERROR_DEVICE_LOST", 5}, "x11"}));

}  // namespace
