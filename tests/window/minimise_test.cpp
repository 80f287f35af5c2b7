// A minimised window under a real window manager (twm on a private Xvfb; the other window
// tests' display has none, where an iconify does nothing): the loop draws no frame while the
// window is iconified and sleeps instead of spinning, then draws again once restored. Once per
// presentation (swapchain, X11 images), under --validate.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "managed_display.hpp"
#include "support/process.hpp"
#include "support/sanitizer_allowance.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
namespace t = crystals::test;

namespace {

// The display (and twm's files) in a folder of the suite's; each test runs in its own.
class Minimised : public testing::TestWithParam<std::string> {
  protected:
    static void SetUpTestSuite() {
        suiteDir_ = new t::TempDir;
        display_ = new t::ManagedDisplay(suiteDir_->path());
    }
    static void TearDownTestSuite() {
        delete display_;
        display_ = nullptr;
        delete suiteDir_;
    }
    fs::path workDir(const std::string& name) const {
        const fs::path dir = dir_ / name;
        fs::create_directories(dir);
        return dir;
    }
    std::vector<std::string> program(std::vector<std::string> args) const {
        std::vector<std::string> argv = {CRYSTALS_BIN, "--validate", "--gpu",  "llvmpipe",
                                         "--present",  GetParam(),   "--size", "480x270"};
        argv.insert(argv.end(), args.begin(), args.end());
        return argv;
    }
    t::SpawnOptions options(const fs::path& dir) const {
        return {.cwd = dir, .log = dir / "log.txt", .env = {{"DISPLAY", display_->name()}}};
    }
    static t::TempDir* suiteDir_;
    static t::ManagedDisplay* display_;

  private:
    t::TempDir dir_;
};
t::TempDir* Minimised::suiteDir_ = nullptr;
t::ManagedDisplay* Minimised::display_ = nullptr;

// 80 ticks, 60 of them iconified: only the ticks before and after are drawn.
TEST_P(Minimised, NoFrameIsDrawnWhileIconified) {
    const fs::path dir = workDir("scripted_" + GetParam());
    const int status =
        t::run(program({"--script", "iconify@10,restore@70,P@75,Escape@80"}), options(dir));
    const std::string log = t::readFile(dir / "log.txt");
    ASSERT_EQ(status, 0) << log;
    EXPECT_EQ(log.find("[warning]"), std::string::npos) << log;
    EXPECT_EQ(log.find("[error]"), std::string::npos) << log;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(window: (\d+) frames presented)"))) << log;
    const int frames = std::stoi(m[1].str());
    // 20 when the window manager acts at once; a few ticks of its latency on either side.
    EXPECT_GE(frames, 15) << log;
    EXPECT_LE(frames, 35) << "frames were drawn while iconified: " << log;
    EXPECT_NE(log.find("screenshot: wrote"), std::string::npos) << "nothing drawn after restore";
}

// Minimised and restored through X (xdotool asks twm), without a script: the process uses no
// CPU while iconified, renders again once restored, and Escape still ends it.
TEST_P(Minimised, TheLoopSleepsWhileIconified) {
    const fs::path dir = workDir("xdotool_" + GetParam());
    const pid_t pid = t::spawn(program({}), options(dir));
    const std::map<std::string, std::optional<std::string>> env = {{"DISPLAY", display_->name()}};
    auto xdotool = [&](std::vector<std::string> args, double timeout = 30.0) {
        args.insert(args.begin(), "xdotool");
        const std::string out = dir / "xdotool.txt";
        const int status = t::run(args, {.cwd = dir, .log = out, .env = env}, timeout);
        EXPECT_EQ(status, 0) << args[1] << ": " << t::readFile(out);
        return t::readFile(out);
    };
    std::string id = xdotool({"search", "--sync", "--pid", std::to_string(pid), "--name",
                              "^Demo Math - [0-9.]+ frames/s"},
                             60.0);
    id = id.substr(0, id.find('\n'));
    if (id.empty()) {
        t::kill(pid);
        FAIL() << "the window did not show frames/s: " << t::readFile(dir / "log.txt");
    }
    auto cpuOverASecond = [&] {
        const double before = t::cpuSeconds(pid);
        std::this_thread::sleep_for(std::chrono::seconds(1));
        return t::cpuSeconds(pid) - before;
    };
    xdotool({"windowminimize", "--sync", id});
    // The frames already in flight finish first (slowly on a loaded machine, where a starved
    // process can look quiet for a moment): wait, at most 10 s, for three quiet tenths of a
    // second in a row before measuring. A loop that keeps drawing never gets them.
    for (int i = 0, quiet = 0; i < 100 && quiet < 3; ++i) {
        const double before = t::cpuSeconds(pid);
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        quiet = t::cpuSeconds(pid) - before < 0.005 ? quiet + 1 : 0;
    }
    const double minimised = cpuOverASecond();
    xdotool({"windowmap", "--sync", id});
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const double restored = cpuOverASecond();
    xdotool({"key", "--window", id, "Escape"});
    const auto status = t::waitFor(pid, 10.0);
    if (!status) t::kill(pid);
    const std::string log = t::readFile(dir / "log.txt");
    ASSERT_TRUE(status.has_value()) << "Escape did not end the program: " << log;
    EXPECT_EQ(*status, 0) << log;
    EXPECT_EQ(log.find("[warning]"), std::string::npos) << log;
    EXPECT_LT(minimised, 0.05 * t::kSanitizerAllowance)
        << "CPU seconds in one second while iconified; " << log;
    // Once restored it draws again. How much CPU that gets depends on the machine's load (a
    // loaded 2-core machine gave it 0.06 s of a second), so the check is that it works at all,
    // and several times more than while iconified: no absolute speed (benchmarks measure that).
    EXPECT_GT(restored, std::max(0.02, 4 * minimised))
        << "CPU seconds in one second once restored, against " << minimised << " while iconified; "
        << log;
}

INSTANTIATE_TEST_SUITE_P(Present, Minimised, testing::Values("swapchain", "x11"),
                         [](const testing::TestParamInfo<std::string>& info) {
                             return info.param;
                         });

}  // namespace
