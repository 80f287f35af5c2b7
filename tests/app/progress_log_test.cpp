// Progress lines for logs from the real program (lavapipe, validation on), standard error to a
// file as on a render farm: driven by frame counts (--progress Nf), never by the clock. Each
// line is parsed whole; the counts, their order and the closing line are checked.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "sequence_support.hpp"
#include "support/process.hpp"
#include "support/pseudo_terminal.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

struct ProgressLine {
    uint32_t done, total, kept;
    double fps, elapsed;
    std::optional<double> left;
    size_t encoding;
    std::string state;
};

// Every line of `log` that starts with "progress"; a test failure for one not in the format.
std::vector<ProgressLine> progressLines(const std::string& log) {
    static const std::regex format(
        "progress frames=(\\d+)/(\\d+) fps=(\\d+\\.\\d\\d) elapsed_s=(\\d+\\.\\d) "
        "left_s=(\\d+\\.\\d|unknown) encoding=(\\d+) kept=(\\d+) "
        "state=(running|done|stopped|failed)");
    std::vector<ProgressLine> lines;
    std::istringstream in(log);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("progress", 0) != 0) continue;
        std::smatch m;
        if (!std::regex_match(line, m, format)) {
            ADD_FAILURE() << "not a progress line: \"" << line << "\"";
            continue;
        }
        lines.push_back({uint32_t(std::stoul(m[1])), uint32_t(std::stoul(m[2])),
                         uint32_t(std::stoul(m[7])), std::stod(m[3]), std::stod(m[4]),
                         m[5] == "unknown" ? std::nullopt : std::optional(std::stod(m[5])),
                         size_t(std::stoul(m[6])), m[8]});
    }
    return lines;
}

std::vector<uint32_t> doneCounts(const std::vector<ProgressLine>& lines) {
    std::vector<uint32_t> done;
    for (const ProgressLine& l : lines) done.push_back(l.done);
    return done;
}

// Frames passed never go back, nor the time; the total is the range's; nothing kept.
void expectOrdered(const std::vector<ProgressLine>& lines, uint32_t total) {
    for (size_t i = 0; i < lines.size(); ++i) {
        EXPECT_EQ(lines[i].total, total);
        EXPECT_EQ(lines[i].kept, 0u);
        if (i == 0) continue;
        EXPECT_GE(lines[i].done, lines[i - 1].done);
        EXPECT_GE(lines[i].elapsed, lines[i - 1].elapsed);
    }
}

class ProgressLog : public testing::Test {
  protected:
    // The run's standard error (its standard output apart).
    std::string run(const std::vector<std::string>& args,
                    std::map<std::string, std::optional<std::string>> env = {}, int status = 0) {
        const fs::path errors = dir_.path() / ("stderr" + std::to_string(runs_++) + ".log");
        const int got =
            crystals::test::run(headlessCommand(args, "64x36"), {.cwd = dir_.path(),
                                                                 .log = dir_.path() / "stdout.log",
                                                                 .errors = errors,
                                                                 .env = std::move(env)});
        const std::string log = readFile(errors);
        EXPECT_EQ(got, status) << log;
        return log;
    }
    // Without CRYSTALS_PROGRESS, whatever the environment of the test.
    static std::map<std::string, std::optional<std::string>> unset() {
        return {{"CRYSTALS_PROGRESS", std::nullopt}};
    }
    TempDir dir_;
    int runs_ = 0;
};

// A piece of 12 frames from frame 30, a line every 5: 5, 10, then the closing line at 12 after
// the last frame, before the output's "wrote" line; no terminal line in the file.
TEST_F(ProgressLog, ALineEveryNFramesThenTheClosingOne) {
    const std::string log =
        run({"--first-frame", "30", "--frames", "12", "--progress", "5f", "--out", "f-%04d.png"},
            unset());
    const auto lines = progressLines(log);
    EXPECT_EQ(doneCounts(lines), (std::vector<uint32_t>{5, 10, 12})) << log;
    expectOrdered(lines, 12);
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_EQ(lines[0].state, "running");
    EXPECT_EQ(lines[1].state, "running");
    EXPECT_EQ(lines.back().state, "done");
    EXPECT_EQ(lines.back().encoding, 0u);
    EXPECT_EQ(lines.back().left, 0.0);
    EXPECT_GT(lines.back().fps, 0.0);
    EXPECT_EQ(log.find('\r'), std::string::npos) << log;
    EXPECT_LT(log.find("state=done"), log.find("wrote 12 frames")) << log;
    EXPECT_TRUE(fs::exists(dir_.path() / "f-0041.png"));
}

// CRYSTALS_PROGRESS asks the same without an option; the option wins over it; empty, it is
// unset, and a log gets no progress at all, as without it.
TEST_F(ProgressLog, TheVariableAsksForLinesAndTheOptionWins) {
    std::string log = run({"--frames", "9", "--out", "f-%04d.png"}, {{"CRYSTALS_PROGRESS", "4f"}});
    auto lines = progressLines(log);
    EXPECT_EQ(doneCounts(lines), (std::vector<uint32_t>{4, 8, 9})) << log;
    expectOrdered(lines, 9);
    log = run({"--frames", "7", "--progress", "3f", "--out", "f-%04d.png"},
              {{"CRYSTALS_PROGRESS", "1f"}});
    lines = progressLines(log);
    EXPECT_EQ(doneCounts(lines), (std::vector<uint32_t>{3, 6, 7})) << log;
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines.back().state, "done");
    log = run({"--frames", "3", "--out", "f-%04d.png"}, {{"CRYSTALS_PROGRESS", ""}});
    EXPECT_TRUE(progressLines(log).empty()) << log;
    EXPECT_EQ(log.find("frame "), std::string::npos) << log;
}

// A bad variable is a usage error naming it, before any rendering.
TEST_F(ProgressLog, ABadVariableIsAUsageError) {
    for (const char* bad : {"0f", "-3s", "soon", "10"}) {
        const std::string log = run({"--frames", "2"}, {{"CRYSTALS_PROGRESS", bad}}, 2);
        EXPECT_NE(log.find(std::string("CRYSTALS_PROGRESS: expected a period") + ": seconds as "),
                  std::string::npos)
            << log;
        EXPECT_NE(log.find(std::string("got \"") + bad + "\""), std::string::npos) << log;
        EXPECT_FALSE(fs::exists(dir_.path() / "crystals.png"));
    }
}

// SIGTERM half-way: the closing line says stopped, at the count the warning gives.
TEST_F(ProgressLog, ASignalEndsWithAStoppedLine) {
    const fs::path errors = dir_.path() / "stopped.log";
    fs::create_directories(dir_.path() / "frames");
    const pid_t pid = spawn(
        headlessCommand({"--frames", "1000000", "--progress", "1f", "--out", "frames/f-%04d.png"},
                        "64x36"),
        {.cwd = dir_.path(), .log = dir_.path() / "stdout.log", .errors = errors, .env = unset()});
    // Complete lines only: the file is read while it is written.
    const auto written = [&] {
        const std::string log = readFile(errors);
        return log.substr(0, log.rfind('\n') + 1);
    };
    std::optional<int> early;  // an exit before the lines came
    const bool came = waitUntil(
        [&] { return progressLines(written()).size() >= 3 || (early = waitFor(pid, 0.0)); }, 120);
    if (!came) kill(pid);
    ASSERT_TRUE(came) << "no 3 lines in 120 s\n" << readFile(errors);
    ASSERT_FALSE(early) << "exited " << *early << " before 3 lines\n" << readFile(errors);
    ASSERT_EQ(::kill(pid, SIGTERM), 0);
    const std::optional<int> status = waitFor(pid, 30);
    if (!status) kill(pid);
    ASSERT_TRUE(status);
    const std::string log = readFile(errors);
    EXPECT_EQ(*status, 143) << log;
    const auto lines = progressLines(log);
    expectOrdered(lines, 1000000);
    ASSERT_GE(lines.size(), 4u) << log;
    for (size_t i = 0; i + 1 < lines.size(); ++i) {
        EXPECT_EQ(lines[i].state, "running");
        EXPECT_EQ(lines[i].done, i + 1);  // one line per frame
    }
    EXPECT_EQ(lines.back().state, "stopped");
    EXPECT_NE(log.find("stopped after " + std::to_string(lines.back().done) + " frame(s)"),
              std::string::npos)
        << log;
}

// An error part way (a dangling link where frame 3 goes): the lines, then exactly one closing
// line that says failed, before the error.
TEST_F(ProgressLog, AnErrorEndsWithAFailedLine) {
    fs::create_symlink("missing.png", dir_.path() / "f-0003.png");
    const std::string log =
        run({"--frames", "6", "--progress", "1f", "--out", "f-%04d.png"}, unset(), 1);
    const auto lines = progressLines(log);
    ASSERT_FALSE(lines.empty()) << log;
    expectOrdered(lines, 6);
    for (size_t i = 0; i + 1 < lines.size(); ++i) EXPECT_EQ(lines[i].state, "running") << log;
    EXPECT_EQ(lines.back().state, "failed") << log;
    EXPECT_LT(log.find("state=failed"), log.find("a symbolic link to a missing file")) << log;
}

// --benchmark's warm-up frame is not one of its --frames: the lines count the timed ones.
TEST_F(ProgressLog, TheBenchmarkCountsItsTimedFrames) {
    const std::string log = run({"--benchmark", "--frames", "3", "--progress", "1f"}, unset());
    const auto lines = progressLines(log);
    EXPECT_EQ(doneCounts(lines), (std::vector<uint32_t>{1, 2, 3})) << log;
    expectOrdered(lines, 3);
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines.back().state, "done");
}

// Asked on a terminal: the same lines, each a line of its own (the pty writes \r\n), instead
// of the line redrawn in place.
TEST_F(ProgressLog, AskedOnATerminalTheLinesReplaceTheRedrawnLine) {
    const auto [status, seen] = runOnTerminal(
        headlessCommand({"--frames", "5", "--progress", "2f", "--out", "f-%d.png"}, "64x36"),
        {.cwd = dir_.path(), .log = dir_.path() / "stdout.log", .env = unset()}, 120.0);
    ASSERT_TRUE(status) << "no end within 120 s";
    EXPECT_EQ(*status, 0) << seen;
    EXPECT_EQ(seen.find("frame 1/5"), std::string::npos) << seen;
    for (size_t at = seen.find('\r'); at != std::string::npos; at = seen.find('\r', at + 1))
        EXPECT_EQ(seen.substr(at, 2), "\r\n") << "a line redrawn in place:\n" << seen;
    std::string lf;
    for (const char c : seen)
        if (c != '\r') lf += c;
    EXPECT_EQ(doneCounts(progressLines(lf)), (std::vector<uint32_t>{2, 4, 5})) << seen;
}

}  // namespace
