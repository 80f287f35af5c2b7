// --skip-existing on the real program (lavapipe, validation on), real files and real signals: a
// piece killed with SIGKILL half-way and run again completes its range with the bytes of one
// uninterrupted run; damaged frames are rendered again with a warning each; kept frames are
// neither rewritten nor drawn (the fault layer makes every vkQueueSubmit past a budget fail);
// a killed run's temporaries go, a live writer's stay; outputs that are not a pattern refuse it.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sequence_support.hpp"
#include "support/expect_contains.hpp"
#include "support/frame_names.hpp"
#include "support/logged_runs.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"
#include "support/text_search.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

class Resume : public LoggedRuns {
  protected:
    Result run(const std::vector<std::string>& argv,
               std::map<std::string, std::optional<std::string>> env = {}) {
        return runLogged(argv, {.env = env});
    }

    // Frames first .. first + count - 1 into `folder`/f-%04d.png, with --skip-existing when
    // `resume`.
    Result frames(const std::string& folder, int first, int count, bool resume = false,
                  const std::string& size = "160x90") {
        fs::create_directories(work() / folder);
        std::vector<std::string> args = {"--first-frame", std::to_string(first),
                                         "--frames",      std::to_string(count),
                                         "--out",         folder + "/f-%04d.png"};
        if (resume) args.push_back("--skip-existing");
        return run(headlessCommand(args, size));
    }

    // The files of frames first .. first + count - 1 of `folder`, by name.
    std::map<std::string, std::string> contents(const std::string& folder, int first, int count) {
        std::map<std::string, std::string> files;
        for (int k = first; k < first + count; ++k)
            files[pngName(k)] = readFile(work() / folder / pngName(k));
        return files;
    }
};

// The farm's case: a piece preempted with SIGKILL (no handler runs), requeued with the same
// command line plus --skip-existing.
TEST_F(Resume, APieceKilledHalfWayResumesToTheBytesOfOneRun) {
    const int first = 30, count = 200;
    Result r = frames("one", first, count);
    ASSERT_EQ(r.status, 0) << r.output;
    const auto reference = contents("one", first, count);

    fs::create_directories(work() / "piece");
    const pid_t pid = spawn(headlessCommand({"--first-frame", std::to_string(first), "--frames",
                                             std::to_string(count), "--out", "piece/f-%04d.png"}),
                            {.cwd = work(), .log = work() / "killed.log"});
    const auto written = [&] {
        size_t n = 0;
        for (const std::string& name : namesIn(work() / "piece")) n += name[0] == 'f' ? 1 : 0;
        return n;
    };
    ASSERT_TRUE(waitUntil([&] { return written() >= 10; }, 120)) << readFile(work() / "killed.log");
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    const std::optional<int> status = waitFor(pid, 30);
    ASSERT_TRUE(status);
    EXPECT_EQ(*status, -1);  // killed by the signal
    const size_t left = written();
    ASSERT_LT(left, size_t(count)) << "the piece had finished before it was killed";

    r = frames("piece", first, count, true);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output, "--skip-existing: kept " + std::to_string(left) + " of " +
                                  std::to_string(count) + " frames");
    EXPECT_CONTAINS(r.output, "wrote " + std::to_string(count - left) + " frames as");
    EXPECT_EQ(r.output.find("not a complete frame"), std::string::npos) << r.output;
    EXPECT_TRUE(temporariesIn(work() / "piece").empty());  // the killed run's are swept
    EXPECT_EQ(namesIn(work() / "piece"), namesIn(work() / "one"));
    for (const auto& [name, bytes] : reference) {
        ASSERT_FALSE(bytes.empty()) << name;
        EXPECT_TRUE(bytes == readFile(work() / "piece" / name)) << name << " differs";
    }
}

// A truncated frame, a corrupt one and one of another size: each named once in a warning with
// what is wrong, and rendered again.
TEST_F(Resume, DamagedFramesAreRenderedAgainWithAWarningEach) {
    Result r = frames("frames", 0, 6);
    ASSERT_EQ(r.status, 0) << r.output;
    const auto reference = contents("frames", 0, 6);
    const fs::path dir = work() / "frames";
    fs::resize_file(dir / pngName(1), fs::file_size(dir / pngName(1)) / 2);
    {
        std::fstream corrupt(dir / pngName(2), std::ios::in | std::ios::out | std::ios::binary);
        corrupt.seekp(long(fs::file_size(dir / pngName(2)) / 2));
        corrupt.put('\x5a');
    }
    r = frames("small", 3, 1, false, "64x36");
    ASSERT_EQ(r.status, 0) << r.output;
    fs::rename(work() / "small" / pngName(3), dir / pngName(3));

    r = frames("frames", 0, 6, true);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output, "kept 3 of 6 frames");
    EXPECT_CONTAINS(r.output, "frames/f-0001.png is not a complete frame (truncated");
    EXPECT_CONTAINS(r.output, "frames/f-0002.png is not a complete frame (chunk IDAT is corrupt");
    EXPECT_CONTAINS(r.output, "frames/f-0003.png is not a complete frame (64x36, not 160x90)");
    for (int k = 0; k < 6; ++k)
        EXPECT_EQ(occurrences(r.output, pngName(k) + " is not"), k >= 1 && k <= 3 ? 1u : 0u);
    EXPECT_TRUE(contents("frames", 0, 6) == reference) << "the frames differ from one run's";
}

// A frame kept is the same file afterwards: same inode, same modification time.
TEST_F(Resume, KeptFramesAreNotRewritten) {
    Result r = frames("frames", 10, 6);
    ASSERT_EQ(r.status, 0) << r.output;
    const auto reference = contents("frames", 10, 6);
    const fs::path dir = work() / "frames";
    std::map<std::string, struct stat> before;
    for (const auto& [name, bytes] : reference)
        ASSERT_EQ(::stat((dir / name).c_str(), &before[name]), 0);
    // 12 and 14, both even: a slot chosen by frame number would hand on 14's pixels as 12's.
    fs::remove(dir / pngName(12));
    fs::remove(dir / pngName(14));

    r = frames("frames", 10, 6, true);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output, "kept 4 of 6 frames");
    EXPECT_CONTAINS(r.output, "wrote 2 frames as");
    for (const auto& [name, old] : before) {
        struct stat now {};
        ASSERT_EQ(::stat((dir / name).c_str(), &now), 0) << name;
        const bool kept = name != pngName(12) && name != pngName(14);
        EXPECT_EQ(now.st_ino == old.st_ino, kept) << name;
        if (kept) {
            EXPECT_EQ(now.st_mtim.tv_sec, old.st_mtim.tv_sec) << name;
            EXPECT_EQ(now.st_mtim.tv_nsec, old.st_mtim.tv_nsec) << name;
        }
    }
    EXPECT_TRUE(contents("frames", 10, 6) == reference) << "the frames differ from one run's";
    EXPECT_TRUE(temporariesIn(dir).empty());
}

// Progress lines for logs count kept frames in `frames` and in `kept`, and close at the range's
// total: a resumed piece's log says how far the whole piece is, not only what was drawn.
TEST_F(Resume, ProgressLinesCountKeptFrames) {
    Result r = frames("frames", 10, 6);
    ASSERT_EQ(r.status, 0) << r.output;
    fs::remove(work() / "frames" / pngName(12));
    fs::remove(work() / "frames" / pngName(14));
    r = run(headlessCommand({"--first-frame", "10", "--frames", "6", "--out", "frames/f-%04d.png",
                             "--skip-existing", "--progress", "1f"},
                            "160x90"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output, "progress frames=1/6 ");  // frame 10, kept
    EXPECT_EQ(occurrences(r.output, "state=done"), 1u) << r.output;
    const size_t done = r.output.find("state=done");
    const size_t line = r.output.rfind("progress frames=", done);
    ASSERT_NE(line, std::string::npos) << r.output;
    const std::string closing = r.output.substr(line, done - line);
    EXPECT_CONTAINS(closing, "frames=6/6 ");
    EXPECT_CONTAINS(closing, "kept=4 ");
}

// With --overlay: kept frames still enter its frame-time plot, so the frames drawn after them
// are the bytes of one run (640x360: the plot is on screen).
TEST_F(Resume, OverlayFramesAfterKeptOnesMatchOneRun) {
    const auto overlay = [&](bool resume) {
        std::vector<std::string> args = {"--overlay", "--frames", "6", "--out", "o/f-%04d.png"};
        if (resume) args.push_back("--skip-existing");
        return run(headlessCommand(args, "640x360"));
    };
    fs::create_directories(work() / "o");
    Result r = overlay(false);
    ASSERT_EQ(r.status, 0) << r.output;
    const auto reference = contents("o", 0, 6);
    for (const int k : {1, 2, 4}) fs::remove(work() / "o" / pngName(k));
    r = overlay(true);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output, "kept 3 of 6 frames");
    EXPECT_TRUE(contents("o", 0, 6) == reference) << "the frames differ from one run's";
}

// Kept frames are not drawn: with every vkQueueSubmit past the 20th failing (the uploads take
// about 8), a resume of 30 frames all kept succeeds, where drawing them fails.
TEST_F(Resume, KeptFramesAreNotDrawn) {
    Result r = frames("frames", 0, 30);
    ASSERT_EQ(r.status, 0) << r.output;
    const std::map<std::string, std::optional<std::string>> fault = {
        {"XDG_DATA_HOME", CRYSTALS_FAULT_LAYER_HOME},
        {"CRYSTALS_FAULT_LAYER", "1"},
        {"CRYSTALS_FAULT_CALL", "vkQueueSubmit"},
        {"CRYSTALS_FAULT_AFTER", "20"}};
    const std::vector<std::string> resume =
        headlessCommand({"--frames", "30", "--out", "frames/f-%04d.png", "--skip-existing"});
    r = run(resume, fault);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output, "kept 30 of 30 frames");
    EXPECT_EQ(r.output.find("fault layer"), std::string::npos) << r.output;
    // The same budget does not draw them: the layer counts.
    fs::create_directories(work() / "again");
    r = run(headlessCommand({"--frames", "30", "--out", "again/f-%04d.png"}), fault);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_CONTAINS(r.output, "fault layer: vkQueueSubmit");
}

// A resume removes the temporaries of its own frames that a killed run left, and only those:
// one that a live process holds locked, one of another piece's frame and another file's stay.
TEST_F(Resume, StaleTemporariesOfTheRangeGoLiveOnesStay) {
    Result r = frames("frames", 0, 4);
    ASSERT_EQ(r.status, 0) << r.output;
    const fs::path dir = work() / "frames";
    const auto plant = [&](const std::string& name) {
        std::ofstream(dir / name) << "half a frame";
        return dir / name;
    };
    plant(".f-0002.png.tmp-999999-0");                        // a killed run's
    const fs::path live = plant(".f-0003.png.tmp-999998-3");  // a live writer's: locked
    const int fd = ::open(live.c_str(), O_RDONLY | O_CLOEXEC);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
    plant(".f-0009.png.tmp-999999-0");  // another piece's frame
    plant(".notes.txt.tmp-999999-0");   // another file's
    fs::remove(dir / pngName(2));

    r = frames("frames", 0, 4, true);
    ::close(fd);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output, "kept 3 of 4 frames");
    EXPECT_CONTAINS(r.output, "removed 1 temporary file(s) of this range that a killed run left");
    EXPECT_CONTAINS(r.output, "left 1 temporary file(s) of this range that a running process");
    const std::vector<std::string> temporaries = temporariesIn(dir);
    EXPECT_EQ(temporaries,
              (std::vector<std::string>{".f-0003.png.tmp-999998-3", ".f-0009.png.tmp-999999-0",
                                        ".notes.txt.tmp-999999-0"}));
}

// Outputs that are not a frame pattern: a usage error (exit 2) naming the option, what the
// output is and what it needs; nothing is written.
TEST_F(Resume, OutputsThatAreNotAPatternRefuseIt) {
    const std::string needs = "keeping the frames that exist needs";
    const std::pair<std::vector<std::string>, std::string> cases[] = {
        {headlessCommand({"--skip-existing", "--out", "anim.mp4"}),
         "--skip-existing: --out \"anim.mp4\" is a video, written whole; " + needs +
             " a pattern such as frame-%04d.png"},
        {headlessCommand({"--skip-existing", "--out", "anim.webm", "--frames", "3"}),
         "--out \"anim.webm\" is a video"},
        {headlessCommand({"--skip-existing", "--out", "one.png"}),
         "--skip-existing: --out \"one.png\" is one PNG; " + needs},
        {headlessCommand({"--skip-existing"}),
         "--skip-existing: without --out the run writes one PNG (crystals.png); " + needs},
        {headlessCommand({"--skip-existing", "--out", "-"}),
         "--skip-existing: --out \"-\" is standard output; " + needs},
        {{CRYSTALS_BIN, "--benchmark", "--frames", "2", "--skip-existing"},
         "--skip-existing: --benchmark writes no files; " + needs +
             " --headless with --out a pattern such as frame-%04d.png"},
        {{CRYSTALS_BIN, "--skip-existing", "--frames", "2", "--out", "f-%04d.png"},
         "--skip-existing: the window draws every frame; " + needs},
    };
    for (const auto& [argv, message] : cases) {
        const Result r = run(argv);
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_CONTAINS(r.output, message);
    }
    for (const std::string& name : namesIn(work()))
        EXPECT_TRUE(name.starts_with("run") && name.ends_with(".log")) << "written: " << name;
}

}  // namespace
