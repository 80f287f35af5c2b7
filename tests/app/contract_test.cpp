// The crystals program's contract where the man page and the help state it: one exit status
// per kind of refusal (2 for a usage-like one: options that do not go together, an output
// that is a terminal), %% in --out as a literal %, "wrote 1 frame", --export-assets through a
// symbolic link, and CRYSTALS_PROGRESS judged only by the runs it applies to. Each run in a
// folder of the test's own.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "support/logged_runs.hpp"
#include "support/process.hpp"
#include "support/pseudo_terminal.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using crystals::test::readFile;
using crystals::test::Result;

namespace {

class Contract : public crystals::test::LoggedRuns {
  protected:
    // crystals ARGS in the test's folder, with `env` changes, its output in a file.
    Result run(std::vector<std::string> args, crystals::test::SpawnOptions options = {}) {
        args.insert(args.begin(), CRYSTALS_BIN);
        return runLogged(args, options);
    }
    static std::vector<std::string> headless(std::vector<std::string> args) {
        args.insert(args.begin(), {"--headless", "--validate", "--gpu", "llvmpipe"});
        return args;
    }
};

#define EXPECT_HOLDS(text, part) \
    EXPECT_NE((text).find(part), std::string::npos) << "lacks \"" << (part) << "\":\n" << (text)

TEST_F(Contract, OptionsThatDoNotGoTogetherExit2) {
    const Result r = run(headless({"--size", "321x180", "--out", "odd.mp4"}));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_HOLDS(r.output, "--size 321x180 with --out odd.mp4: mp4 video needs an even width");
    EXPECT_HOLDS(r.output, "Try 'crystals --help'.");
}

// --out - on a terminal: refused before rendering with 2, as resgen refuses one.
TEST_F(Contract, AnOutputThatIsATerminalExits2) {
    const int master = crystals::test::openTerminalMaster();
    if (master < 0) GTEST_SKIP() << "no pseudo-terminal";
    const std::string terminal = ::ptsname(master);
    const fs::path errors = work() / "terminal.log";
    std::vector<std::string> args = headless({"--size", "64x36", "--out", "-"});
    args.insert(args.begin(), CRYSTALS_BIN);
    const int status =
        crystals::test::run(args, {.cwd = work(), .log = terminal, .errors = errors});
    ::close(master);
    EXPECT_EQ(status, 2) << readFile(errors);
    EXPECT_HOLDS(readFile(errors), "refusing to write a PNG to a terminal");
}

// %% is a literal % in every --out, not only in a pattern: f-%%.png writes f-%.png.
TEST_F(Contract, PercentPercentIsOnePercent) {
    Result r = run(headless({"--size", "64x36", "--out", "f-%%.png"}));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::is_regular_file(work() / "f-%.png")) << r.output;
    EXPECT_FALSE(fs::exists(work() / "f-%%.png"));
    EXPECT_HOLDS(r.output, "wrote f-%.png");
    r = run(headless({"--size", "64x36", "--frames", "1", "--out", "g-%%-%02d.png"}));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::is_regular_file(work() / "g-%-00.png")) << r.output;
    EXPECT_HOLDS(r.output, "wrote 1 frame as g-%%-%02d.png");
}

// A symbolic link to an empty folder is written through; one to nothing or to a folder that
// is not empty is refused, nothing created.
TEST_F(Contract, ExportAssetsThroughASymbolicLink) {
    fs::create_directories(work() / "empty");
    fs::create_directory_symlink("empty", work() / "link");
    Result r = run({"--export-assets", "link"});
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::is_symlink(work() / "link"));
    EXPECT_TRUE(fs::is_regular_file(work() / "empty/programs/overlay.frag.spv"));
    r = run({"--export-assets", "link"});
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_HOLDS(r.output, "the folder is not empty");
    fs::create_directory_symlink("missing", work() / "dangling");
    r = run({"--export-assets", "dangling"});
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_HOLDS(r.output, "dangling: a symbolic link to a missing folder");
    EXPECT_FALSE(fs::exists(work() / "missing"));
}

// CRYSTALS_PROGRESS is for headless runs without --progress: a bad value does not refuse the
// window (here without a display: exit 4, not 2), --export-assets or --list-gpus.
TEST_F(Contract, TheProgressVariableOnlyForTheRunsItAppliesTo) {
    const std::map<std::string, std::optional<std::string>> bogus = {
        {"CRYSTALS_PROGRESS", "bogus"},
        {"DISPLAY", std::nullopt},
        {"WAYLAND_DISPLAY", std::nullopt}};
    Result r = run({"--export-assets", "assets"}, {.env = bogus});
    EXPECT_EQ(r.status, 0) << r.output;
    r = run({"--list-gpus"}, {.env = bogus});
    EXPECT_EQ(r.status, 0) << r.output;
    r = run({}, {.env = bogus});
    EXPECT_EQ(r.status, 4) << r.output;
    EXPECT_HOLDS(r.output, "no display found");
    r = run(headless({"--size", "64x36"}), {.env = bogus});
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_HOLDS(r.output, "CRYSTALS_PROGRESS: expected a period");
}

}  // namespace
