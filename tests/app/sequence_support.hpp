// What the sequence and video tests share (CRYSTALS_BIN defined by the build): the command, the
// children of a crystals process (its ffmpeg), bounded waits, and the names a run leaves in
// its folder.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "support/process.hpp"

namespace crystals::test {

// `crystals` headless on lavapipe under validation at `size`, then `args`: the blur and events
// that start all three animations (160x90 and a few frames keep each run short).
inline std::vector<std::string> headlessCommand(const std::vector<std::string>& args,
                                                const std::string& size = "160x90") {
    std::vector<std::string> all = {CRYSTALS_BIN, "--headless", "--validate",   "--gpu",
                                    "llvmpipe",   "--size",     size,           "--effects",
                                    "blur",       "--events",   "F@0,G@10,H@20"};
    all.insert(all.end(), args.begin(), args.end());
    return all;
}

// The children of `pid` (its threads' children lists), for ffmpeg under crystals.
inline std::vector<pid_t> childrenOf(pid_t pid) {
    std::vector<pid_t> children;
    const std::filesystem::path tasks = "/proc/" + std::to_string(pid) + "/task";
    std::error_code ec;
    for (const auto& task : std::filesystem::directory_iterator(tasks, ec)) {
        std::ifstream in(task.path() / "children");
        pid_t child;
        while (in >> child) children.push_back(child);
    }
    return children;
}

// Waits up to `seconds` for `ready`; false on time-out.
template <typename F>
bool waitUntil(F ready, double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!ready()) {
        if (std::chrono::steady_clock::now() > deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return true;
}

// The names in `dir` (not recursive), sorted.
inline std::set<std::string> namesIn(const std::filesystem::path& dir) {
    std::set<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        names.insert(entry.path().filename().string());
    return names;
}

// Names in `dir` that are temporaries of an atomic write (".NAME.tmp-...").
inline std::vector<std::string> temporariesIn(const std::filesystem::path& dir) {
    std::vector<std::string> found;
    for (const std::string& name : namesIn(dir))
        if (name.find(".tmp-") != std::string::npos) found.push_back(name);
    return found;
}

// ffmpeg's pid once `crystals` runs it and frames flow: its temporary in `dir` has a header
// (which ffmpeg writes once the first frame came), and half a second later; 0 after 60 s.
inline pid_t streamingFfmpeg(pid_t crystals, const std::filesystem::path& dir) {
    pid_t ffmpeg = 0;
    const bool started = waitUntil(
        [&] {
            const auto children = childrenOf(crystals);
            if (!children.empty()) ffmpeg = children.front();
            const auto temporaries = temporariesIn(dir);
            std::error_code ec;
            return ffmpeg > 0 && temporaries.size() == 1 &&
                   std::filesystem::file_size(dir / temporaries.front(), ec) > 0 && !ec;
        },
        60);
    if (!started) return 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    return ffmpeg;
}

struct EndlessVideo {
    pid_t crystals;
    pid_t ffmpeg;  // 0: no frames reached an ffmpeg within 60 s
};

// `crystals` at 64x36 rendering frames without end into the video `out` in `dir` (its output in
// `log`), and its ffmpeg once frames flow.
inline EndlessVideo startEndlessVideo(const std::string& out, const std::filesystem::path& dir,
                                      const std::filesystem::path& log) {
    const pid_t pid = spawn(headlessCommand({"--frames", "1000000", "--out", out}, "64x36"),
                            {.cwd = dir, .log = log});
    return {pid, streamingFfmpeg(pid, dir)};
}

// Whether process `pid` is (still) an ffmpeg.
inline bool isFfmpeg(pid_t pid) {
    const std::filesystem::path cmdline = "/proc/" + std::to_string(pid) + "/cmdline";
    return std::filesystem::exists(cmdline) &&
           readFile(cmdline).find("ffmpeg") != std::string::npos;
}

}  // namespace crystals::test
