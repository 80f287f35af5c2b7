// What the Wayland tests share: a test folder, a headless Weston of the test's own, the real
// crystals program run on it with the Wayland GLFW unpacked into the build tree (never
// installed; scripts/lib/common.sh's crystals_fetch_wayland_glfw), every run under
// --validate on lavapipe, and headless renders to compare the window's frames with.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "support/image_compare.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"
#include "weston_session.hpp"

namespace crystals::test {

struct WaylandRun {
    int status = -1;
    std::string log;
    std::vector<Image> shots;  // the window's P screenshots, in order
    std::filesystem::path dir;
};

// Waits up to `seconds` for `text` to appear `count` times in the file `log`.
bool logShows(const std::filesystem::path& log, const std::string& text, size_t count,
              double seconds = 60.0);

class WaylandTest : public testing::Test {
  protected:
    // Starts Weston; skips the test with Weston's reason where it cannot start, and where
    // the Wayland GLFW could not be fetched.
    void startWeston(const WestonConfig& config = {});
    WestonSession& weston() { return *weston_; }
    std::filesystem::path workDir(const std::string& name) const;
    std::vector<std::string> program(std::vector<std::string> args) const;
    SpawnOptions options(const std::filesystem::path& dir) const;
    // crystals with `args` to the end, on the compositor.
    WaylandRun run(const std::string& name, const std::vector<std::string>& args) const;
    // crystals --headless with `args`: its PNG.
    Image headless(const std::string& name, std::vector<std::string> args) const;
    void expectMatch(const Image& actual, const Image& expected, const std::string& what) const;
    void expectClean(const WaylandRun& r) const;

  private:
    TempDir dir_;
    std::unique_ptr<WestonSession> weston_;
};

}  // namespace crystals::test
