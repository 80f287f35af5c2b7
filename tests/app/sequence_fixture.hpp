// What the frame-sequence tests (sequence_*_test.cpp) share: the program headless on lavapipe
// under validation in a temporary folder of the test's own (kept when it fails), ffprobe's view
// of a video and ffmpeg's decoding of one of its frames.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "sequence_support.hpp"
#include "support/expect_contains.hpp"
#include "support/frame_names.hpp"
#include "support/image_compare.hpp"
#include "support/logged_runs.hpp"
#include "support/process.hpp"
#include "support/pseudo_terminal.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace sequence_tests {

using namespace crystals::test;

class Sequence : public LoggedRuns {
  protected:
    static std::vector<std::string> command(const std::vector<std::string>& args,
                                            const std::string& size = "160x90") {
        return headlessCommand(args, size);
    }

    Result run(const std::vector<std::string>& argv,
               std::map<std::string, std::optional<std::string>> env = {}) {
        return runLogged(argv, {.env = env});
    }

    Result headless(const std::vector<std::string>& args) { return run(command(args)); }

    // ffprobe's value of `entry` for the first video stream (after counting frames).
    static std::string probe(const fs::path& video, const std::string& entry) {
        std::string value = output(
            {"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
             "stream=" + entry, "-of", "default=noprint_wrappers=1:nokey=1", video.string()},
            60.0);
        while (!value.empty() && (value.back() == '\n' || value.back() == '\r')) value.pop_back();
        return value;
    }

    // Frame `index` of `video` decoded by ffmpeg to a PNG.
    fs::path decodedFrame(const fs::path& video, int index) {
        const fs::path png = work() / ("decoded-" + std::to_string(index) + ".png");
        const Result r = run({"ffmpeg", "-v", "error", "-i", video.string(), "-vf",
                              "select=eq(n\\," + std::to_string(index) + ")", "-frames:v", "1",
                              "-y", png.string()});
        EXPECT_EQ(r.status, 0) << r.output;
        return png;
    }
};

}  // namespace sequence_tests
