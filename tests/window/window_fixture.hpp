// What every window test shares: the runs of the real program in a test's own folder, their
// screenshots compared with headless renders, and the X11 side (xdotool, x11_grab's pixels,
// the overlay's control rectangles from the log). The fixtures are named (not in an anonymous
// namespace) because their tests are spread over several files of one program.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <thread>

#include "support/image_compare.hpp"
#include "support/process.hpp"
#include "support/sanitizer_allowance.hpp"
#include "support/temp_dir.hpp"
#include "test_display.hpp"
#include "x11_grab_image.hpp"

namespace fs = std::filesystem;
namespace t = crystals::test;

namespace window_tests {

constexpr const char* kSize = "480x270";

struct WindowRun {
    int status = -1;
    std::string log;
    std::vector<t::Image> shots;  // in the order the program wrote them
    std::vector<fs::path> paths;
    fs::path dir;  // the run's working folder
};

inline std::vector<fs::path> screenshotsIn(const fs::path& dir, const std::string& log) {
    std::vector<fs::path> paths;
    static const std::regex line(R"(screenshot: wrote (\S+\.png))");
    for (auto it = std::sregex_iterator(log.begin(), log.end(), line); it != std::sregex_iterator();
         ++it)
        paths.push_back(dir / (*it)[1].str());
    return paths;
}

inline void expectClean(const WindowRun& r) {
    EXPECT_EQ(r.status, 0) << r.log;
    EXPECT_EQ(r.log.find("[warning]"), std::string::npos) << r.log;
    EXPECT_EQ(r.log.find("[error]"), std::string::npos) << r.log;
}

inline void expectDiffer(const t::Image& a, const t::Image& b, const std::string& what) {
    EXPECT_FALSE(t::compareImages(a, b, t::kGoldenTolerance).passed)
        << what << ": the images match";
}

// The share of pixels that differ by more than the golden threshold in a rectangle given in
// fractions of the image (x0, y0 from the top left).
inline double changedShare(const t::Image& a, const t::Image& b, double x0, double y0, double x1,
                           double y1) {
    if (a.width != b.width || a.height != b.height) return 1.0;
    size_t changed = 0, total = 0;
    for (uint32_t y = uint32_t(y0 * a.height); y < uint32_t(y1 * a.height); ++y)
        for (uint32_t x = uint32_t(x0 * a.width); x < uint32_t(x1 * a.width); ++x) {
            const size_t i = (size_t(y) * a.width + x) * 4;
            int d = 0;
            for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a.rgba[i + c] - b.rgba[i + c]));
            changed += d > t::kGoldenTolerance.perPixelThreshold;
            ++total;
        }
    return total ? double(changed) / double(total) : 0.0;
}

using t::readGrab;

inline std::string sizeOf(const t::Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

// The id of the window process `pid` opened, as xdotool finds it within 60 s; empty if none.
inline std::string windowOf(pid_t pid) {
    const std::string id = t::output(
        {"xdotool", "search", "--sync", "--pid", std::to_string(pid), "--name", "^Demo Math"},
        60.0);
    return id.substr(0, id.find('\n'));
}

// Waits up to 20 s for `text` to appear `count` times in the log file `log`.
inline bool logShows(const fs::path& log, const std::string& text, size_t count) {
    for (int i = 0; i < 400; ++i) {
        const std::string now = t::readFile(log);
        size_t n = 0;
        for (size_t at = now.find(text); at != std::string::npos; at = now.find(text, at + 1)) ++n;
        if (n >= count) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
}

// Where to click the overlay control `name`, as xdotool's X and Y: the centre of its rectangle
// in the last "overlay: controls:" line of `log` (Overlay::controlsChange, at -l 0), once that
// line has `name` and `also` (if given). Waits up to 20 s; nullopt if it never does.
inline std::optional<std::array<std::string, 2>> controlCentre(const fs::path& log,
                                                               const std::string& name,
                                                               const std::string& also = {}) {
    const std::string head = "overlay: controls:";
    for (int i = 0; i < 400; ++i) {
        const std::string text = t::readFile(log);
        const size_t at = text.rfind(head);
        const size_t end = at == std::string::npos ? at : text.find('\n', at);
        if (end != std::string::npos) {  // a whole line
            const std::string line = text.substr(at, end - at);
            const size_t item = line.find(" " + name + " at ");
            float x = 0, y = 0, w = 0, h = 0;
            if (item != std::string::npos &&
                (also.empty() || line.find(" " + also + " at ") != std::string::npos) &&
                std::sscanf(line.c_str() + item + name.size() + 5, "%f,%f %fx%f", &x, &y, &w, &h) ==
                    4)
                return std::array{std::to_string(int(x + w / 2)), std::to_string(int(y + h / 2))};
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return std::nullopt;
}

// The program `argv` started in `dir` (its log in dir/log.txt), and the id of its window; the
// id is empty, the program killed and the test failed if no window appeared. (Copied out of
// it rather than bound: clang 14 cannot capture structured bindings in lambdas.)
struct OpenWindow {
    pid_t pid;
    std::string id;
};
inline OpenWindow openWindow(const std::vector<std::string>& argv, const fs::path& dir) {
    const pid_t pid = t::spawn(argv, {.cwd = dir, .log = dir / "log.txt"});
    const std::string id = windowOf(pid);
    if (id.empty()) {
        t::kill(pid);
        ADD_FAILURE() << "the window did not appear: " << t::readFile(dir / "log.txt");
    }
    return {pid, id};
}

// Runs xdotool with `args`, then leaves the program a few frames.
inline void xdotool(std::vector<std::string> args) {
    args.insert(args.begin(), "xdotool");
    EXPECT_EQ(t::run(args, {}), 0) << args[1];
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
}

struct TimedExit {
    std::optional<int> status;  // nullopt: still running after 10 s (then killed)
    double seconds;             // from the call to the exit
};
// Waits for `pid` to end after what the test just asked of it.
inline TimedExit exitAfter(pid_t pid) {
    const auto sent = std::chrono::steady_clock::now();
    const auto status = t::waitFor(pid, 10.0);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    if (!status) t::kill(pid);
    return {status, seconds};
}

// Escape through X: the program `pid` ends cleanly, status 0 and no warning or error in its
// log file `log`, whose text is returned.
inline std::string escapeAndExpectClean(const std::string& id, pid_t pid, const fs::path& log) {
    xdotool({"key", "--window", id, "Escape"});
    const auto [status, seconds] = exitAfter(pid);
    const std::string text = t::readFile(log);
    EXPECT_TRUE(status.has_value()) << "Escape did not end the program: " << text;
    EXPECT_EQ(status.value_or(-1), 0) << text;
    EXPECT_EQ(text.find("[warning]"), std::string::npos) << text;
    EXPECT_EQ(text.find("[error]"), std::string::npos) << text;
    return text;
}

// Every test runs in a temporary folder of its own (kept when it fails, with the failure
// images), one subfolder per program run.
class WindowTest : public testing::Test {
  protected:
    fs::path workDir(const std::string& name) const {
        const fs::path dir = dir_ / name;
        fs::create_directories(dir);
        return dir;
    }

    WindowRun runWindow(const std::string& name, std::vector<std::string> args) const {
        const fs::path dir = workDir(name);
        std::vector<std::string> argv = {CRYSTALS_BIN, "--validate", "--gpu", "llvmpipe"};
        argv.insert(argv.end(), args.begin(), args.end());
        WindowRun r;
        r.dir = dir;
        r.status = t::run(argv, {.cwd = dir, .log = dir / "log.txt"});
        r.log = t::readFile(dir / "log.txt");
        r.paths = screenshotsIn(dir, r.log);
        for (const auto& p : r.paths) r.shots.push_back(t::loadPng(p));
        return r;
    }

    t::Image headless(const std::string& name, std::vector<std::string> args) const {
        const fs::path dir = workDir(name);
        std::vector<std::string> argv = {CRYSTALS_BIN, "--headless", "--validate", "--gpu",
                                         "llvmpipe",   "--out",      "h.png"};
        argv.insert(argv.end(), args.begin(), args.end());
        const int status = t::run(argv, {.cwd = dir, .log = dir / "log.txt"});
        EXPECT_EQ(status, 0) << t::readFile(dir / "log.txt");
        return t::loadPng(dir / "h.png");
    }

    void expectMatch(const t::Image& actual, const t::Image& expected,
                     const std::string& what) const {
        const auto r = t::compareImages(actual, expected, t::kGoldenTolerance);
        if (!r.passed) t::writeFailureImages(dir_.path(), what, actual, expected);
        EXPECT_TRUE(r.passed) << what << ": " << r.summary;
    }

  private:
    t::TempDir dir_;
};

// The parameter: the --present value every window run of the test uses.
class Window : public WindowTest, public testing::WithParamInterface<std::string> {
  protected:
    std::string present() const { return GetParam(); }
    WindowRun run(const std::string& name, std::vector<std::string> args) const {
        args.insert(args.begin(), {"--present", present()});
        return runWindow(name + "_" + present(), args);
    }
    std::vector<std::string> program(std::vector<std::string> args) const {
        std::vector<std::string> argv = {CRYSTALS_BIN, "--validate", "--gpu",
                                         "llvmpipe",   "--present",  present()};
        argv.insert(argv.end(), args.begin(), args.end());
        return argv;
    }
    fs::path dir(const std::string& name) const { return workDir(name + "_" + present()); }
};

}  // namespace window_tests
