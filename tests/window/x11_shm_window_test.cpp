// The window's X11 images through MIT-SHM, on Xvfb and lavapipe under --validate: the program
// takes shared memory there and says so; CRYSTALS_X11_SHM=0 forces XPutImage and says why;
// both paths show the server the very pixels of the headless render of the same frame (read
// back from the server by x11_grab, not the program's own screenshot); a bad value of the
// variable is an error naming it.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "support/image_compare.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"
#include "test_display.hpp"
#include "x11_grab_image.hpp"
#include "x11_image_lines.hpp"

namespace fs = std::filesystem;
namespace t = crystals::test;

namespace {

constexpr const char* kSize = "480x270";
using Env = std::map<std::string, std::optional<std::string>>;

using t::readGrab;

class X11ShmWindow : public testing::Test {
  protected:
    fs::path workDir(const std::string& name) const {
        const fs::path dir = dir_.path() / name;
        fs::create_directories(dir);
        return dir;
    }

    // What a still window (--present x11, `env` set) shows once it draws, read from the server;
    // then Escape. `log` gets the program's log.
    t::Image grabbedWindow(const std::string& name, const Env& env, std::string& log) const {
        const fs::path dir = workDir(name);
        const pid_t pid = t::spawn(
            {CRYSTALS_BIN, "--validate", "--gpu", "llvmpipe", "--present", "x11", "--size", kSize},
            {.cwd = dir, .log = dir / "log.txt", .env = env});
        const std::string found = t::output(
            {"xdotool", "search", "--sync", "--pid", std::to_string(pid), "--name", "^Demo Math"},
            60.0);
        const std::string id = found.substr(0, found.find('\n'));
        if (id.empty()) {
            t::kill(pid);
            ADD_FAILURE() << "the window did not appear: " << t::readFile(dir / "log.txt");
            return {};
        }
        // The title shows frames/s once frames have been drawn (twice a second).
        for (int i = 0; i < 200; ++i) {
            if (t::output({"xdotool", "getwindowname", id}).find("frames/s") != std::string::npos)
                break;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        EXPECT_EQ(t::run({X11_GRAB_BIN, id, (dir / "grab.rgba").string()}, {}), 0);
        EXPECT_EQ(t::run({"xdotool", "key", "--window", id, "Escape"}, {}), 0);
        const std::optional<int> status = t::waitFor(pid, 20.0);
        if (!status) t::kill(pid);
        log = t::readFile(dir / "log.txt");
        EXPECT_EQ(status.value_or(-1), 0) << log;
        EXPECT_EQ(log.find("[warning]"), std::string::npos) << log;
        EXPECT_EQ(log.find("[error]"), std::string::npos) << log;
        return readGrab(dir / "grab.rgba");
    }

    // The headless render of the same frame, opaque (X keeps no alpha).
    t::Image headless() const {
        const fs::path dir = workDir("headless");
        const int status = t::run({CRYSTALS_BIN, "--headless", "--validate", "--gpu", "llvmpipe",
                                   "--size", kSize, "--out", "h.png"},
                                  {.cwd = dir, .log = dir / "log.txt"});
        EXPECT_EQ(status, 0) << t::readFile(dir / "log.txt");
        t::Image image = t::loadPng(dir / "h.png");
        for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
        return image;
    }

    void expectMatch(const t::Image& actual, const t::Image& expected, const std::string& what) {
        const auto r = t::compareImages(actual, expected, t::kGoldenTolerance);
        if (!r.passed) t::writeFailureImages(dir_.path(), what, actual, expected);
        EXPECT_TRUE(r.passed) << what << ": " << r.summary;
    }

    t::TempDir dir_;
};

TEST_F(X11ShmWindow, SharedMemoryAndForcedXPutImageShowTheSameScreen) {
    std::string shmLog, plainLog;
    const t::Image shm = grabbedWindow("shm", {{"CRYSTALS_X11_SHM", std::nullopt}}, shmLog);
    const t::Image plain = grabbedWindow("xputimage", {{"CRYSTALS_X11_SHM", "0"}}, plainLog);
    EXPECT_NE(shmLog.find(t::kShmLine), std::string::npos) << shmLog;
    EXPECT_NE(plainLog.find(t::kForcedPutImageLine), std::string::npos) << plainLog;
    EXPECT_EQ(plainLog.find("MIT-SHM"), std::string::npos) << plainLog;
    const t::Image reference = headless();
    expectMatch(shm, reference, "shm_grab");
    expectMatch(plain, reference, "xputimage_grab");
    EXPECT_TRUE(shm.rgba == plain.rgba) << "the two paths put different pixels";
}

TEST_F(X11ShmWindow, BadVariableValueIsAnErrorNamingIt) {
    const fs::path dir = workDir("bad_value");
    const int status =
        t::run({CRYSTALS_BIN, "--gpu", "llvmpipe", "--present", "x11", "--size", kSize, "--script",
                "Escape@1"},
               {.cwd = dir, .log = dir / "log.txt", .env = {{"CRYSTALS_X11_SHM", "yes"}}});
    const std::string log = t::readFile(dir / "log.txt");
    EXPECT_EQ(status, 1) << log;
    EXPECT_NE(log.find("[error] CRYSTALS_X11_SHM=\"yes\": expected 0"), std::string::npos) << log;
}

}  // namespace

int main(int argc, char** argv) {
    testing::InitGoogleTest(&argc, argv);
    crystals::test::TestDisplay display;  // $DISPLAY, or a private Xvfb while the tests run
    return RUN_ALL_TESTS();
}
