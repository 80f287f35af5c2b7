#include "wayland_fixture.hpp"

#include <unistd.h>

#include <chrono>
#include <regex>
#include <sstream>
#include <string_view>
#include <thread>

namespace fs = std::filesystem;

namespace crystals::test {

bool logShows(const fs::path& log, const std::string& text, size_t count, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
        const std::string now = readFile(log);
        size_t n = 0;
        for (size_t at = now.find(text); at != std::string::npos; at = now.find(text, at + 1)) ++n;
        if (n >= count) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
}

void WaylandTest::startWeston(const WestonConfig& config) {
    // Empty: GLFW 3.4, whose installed libglfw3 has the Wayland platform.
    if (!std::string_view(CRYSTALS_WAYLAND_GLFW).empty() &&
        !fs::exists(fs::path(CRYSTALS_WAYLAND_GLFW) / "libglfw.so.3"))
        GTEST_SKIP() << "no Wayland GLFW at " << CRYSTALS_WAYLAND_GLFW
                     << " (scripts/test unpacks Debian's libglfw3-wayland there with "
                        "scripts/lib/common.sh's crystals_fetch_wayland_glfw, which says why "
                        "when apt-get download cannot fetch it)";
    weston_ = std::make_unique<WestonSession>(dir_.path() / "weston", config);
    if (!weston_->skipReason().empty()) GTEST_SKIP() << weston_->skipReason();
}

fs::path WaylandTest::workDir(const std::string& name) const {
    const fs::path dir = dir_ / name;
    fs::create_directories(dir);
    return dir;
}

std::vector<std::string> WaylandTest::program(std::vector<std::string> args) const {
    args.insert(args.begin(), {CRYSTALS_BIN, "--validate", "--gpu", "llvmpipe"});
    return args;
}

SpawnOptions WaylandTest::options(const fs::path& dir) const {
    return {.cwd = dir, .log = dir / "log.txt", .env = weston_->clientEnv(CRYSTALS_WAYLAND_GLFW)};
}

WaylandRun WaylandTest::run(const std::string& name, const std::vector<std::string>& args) const {
    WaylandRun r;
    r.dir = workDir(name);
    r.status = test::run(program(args), options(r.dir), 180.0);
    r.log = readFile(r.dir / "log.txt");
    static const std::regex line(R"(screenshot: wrote (\S+\.png))");
    for (auto it = std::sregex_iterator(r.log.begin(), r.log.end(), line);
         it != std::sregex_iterator(); ++it)
        r.shots.push_back(loadPng(r.dir / (*it)[1].str()));
    return r;
}

Image WaylandTest::headless(const std::string& name, std::vector<std::string> args) const {
    const fs::path dir = workDir(name);
    args.insert(args.begin(),
                {CRYSTALS_BIN, "--headless", "--validate", "--gpu", "llvmpipe", "--out", "h.png"});
    const int status = test::run(args, {.cwd = dir, .log = dir / "log.txt"});
    EXPECT_EQ(status, 0) << readFile(dir / "log.txt");
    return loadPng(dir / "h.png");
}

void WaylandTest::expectMatch(const Image& actual, const Image& expected,
                              const std::string& what) const {
    const auto r = compareImages(actual, expected, kGoldenTolerance);
    if (!r.passed) writeFailureImages(dir_.path(), what, actual, expected);
    EXPECT_TRUE(r.passed) << what << ": " << r.summary;
}

void WaylandTest::expectClean(const WaylandRun& r) const {
    EXPECT_EQ(r.status, 0) << r.log;
    EXPECT_EQ(r.log.find("[warning]"), std::string::npos) << r.log;
    EXPECT_EQ(r.log.find("[error]"), std::string::npos) << r.log;
    EXPECT_NE(r.log.find("presentation: swapchain"), std::string::npos) << r.log;
}

}  // namespace crystals::test
