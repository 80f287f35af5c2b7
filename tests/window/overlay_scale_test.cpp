// The overlay's panel follows the window's content scale (HiDPI) and its size: on a private
// Xvfb whose X resources say "Xft.dpi: 192" (GLFW's content scale on X11: 2), the layout
// line the window logs (Overlay::layoutChange: the panel's scale, the frame's size and the
// panel's windows) shows scale 2 and windows twice as wide as at the default 96 dpi, and
// after a resize every window lies inside the smaller frame. Under --validate, on lavapipe.
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "support/process.hpp"
#include "support/temp_dir.hpp"
#include "test_display.hpp"

namespace fs = std::filesystem;
namespace t = crystals::test;

namespace {

struct Layout {
    double scale = 0;
    double width = 0, height = 0;                // the frame
    std::vector<std::array<double, 4>> windows;  // x, y, width, height
};

// Every "overlay: scale S in WxH: X,Y WxH; ..." line of `log`, in order.
std::vector<Layout> layoutsIn(const std::string& log) {
    static const std::regex line(R"(overlay: scale ([0-9.]+) in (\d+)x(\d+):([^\n]*))");
    static const std::regex window(R"((-?\d+),(-?\d+) (\d+)x(\d+))");
    std::vector<Layout> out;
    for (auto it = std::sregex_iterator(log.begin(), log.end(), line); it != std::sregex_iterator();
         ++it) {
        Layout l{std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]), {}};
        const std::string rects = (*it)[4];
        for (auto w = std::sregex_iterator(rects.begin(), rects.end(), window);
             w != std::sregex_iterator(); ++w)
            l.windows.push_back(
                {std::stod((*w)[1]), std::stod((*w)[2]), std::stod((*w)[3]), std::stod((*w)[4])});
        out.push_back(l);
    }
    return out;
}

void expectInside(const Layout& l) {
    ASSERT_FALSE(l.windows.empty());
    for (const auto& w : l.windows) {
        EXPECT_GE(w[0], 0) << "in " << l.width << "x" << l.height;
        EXPECT_GE(w[1], 0) << "in " << l.width << "x" << l.height;
        EXPECT_LE(w[0] + w[2], l.width) << "in " << l.width << "x" << l.height;
        EXPECT_LE(w[1] + w[3], l.height) << "in " << l.width << "x" << l.height;
    }
}

// A private Xvfb, stopped whatever the test's outcome.
struct OwnDisplay {
    t::PrivateXvfb x = t::startXvfb();
    ~OwnDisplay() { t::stop(x.pid); }
};

TEST(OverlayScale, FollowsTheContentScaleAndTheWindowSize) {
    t::TempDir dir;
    OwnDisplay display;
    const std::map<std::string, std::optional<std::string>> env{{"DISPLAY", display.x.name}};
    auto runWindow = [&](const std::string& name, const std::string& script) {
        const fs::path log = dir.path() / (name + ".log");
        const int status = t::run({CRYSTALS_BIN, "--validate", "--gpu", "llvmpipe", "--size",
                                   "1280x720", "--overlay", "--script", script},
                                  {.cwd = dir.path(), .log = log, .env = env});
        const std::string text = t::readFile(log);
        EXPECT_EQ(status, 0) << text;
        EXPECT_EQ(text.find("[warning]"), std::string::npos) << text;
        EXPECT_EQ(text.find("[error]"), std::string::npos) << text;
        return text;
    };

    const std::string plainLog = runWindow("dpi96", "Escape@3");
    ASSERT_EQ(t::run({X11_RESOURCES_BIN, "Xft.dpi:\t192\n"}, {.env = env}), 0);
    const std::string hidpiLog = runWindow("dpi192", "size=400x300@3,Escape@6");

    const auto plain = layoutsIn(plainLog), hidpi = layoutsIn(hidpiLog);
    ASSERT_EQ(plain.size(), 1u) << plainLog;
    ASSERT_EQ(hidpi.size(), 2u) << hidpiLog;
    EXPECT_EQ(plain[0].scale, 1.0) << plainLog;
    EXPECT_EQ(hidpi[0].scale, 2.0) << hidpiLog;
    EXPECT_EQ(hidpi[1].scale, 2.0) << hidpiLog;
    ASSERT_FALSE(plain[0].windows.empty());
    ASSERT_EQ(hidpi[0].windows.size(), plain[0].windows.size()) << hidpiLog;
    for (size_t i = 0; i < plain[0].windows.size(); ++i)
        EXPECT_EQ(hidpi[0].windows[i][2], 2 * plain[0].windows[i][2]) << "window " << i;
    EXPECT_EQ(hidpi[1].width, 400);
    EXPECT_EQ(hidpi[1].height, 300);
    for (const Layout& l : {plain[0], hidpi[0], hidpi[1]}) expectInside(l);
}

}  // namespace
