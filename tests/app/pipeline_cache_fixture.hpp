// The fixture of the pipeline cache tests (pipeline_cache_test.cpp, pipeline_cache_links_test.cpp):
// crystals headless on lavapipe under validation, XDG_CACHE_HOME in the test's own folder.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace crystals::test::cache {

namespace fs = std::filesystem;

using Env = std::map<std::string, std::optional<std::string>>;

struct RunResult {
    int status;
    std::string log;
};

inline size_t count(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

inline uint32_t littleEndian32(const std::string& bytes, size_t offset) {
    uint32_t value = 0;
    for (size_t i = 0; i < 4; ++i) value |= uint32_t(uint8_t(bytes[offset + i])) << (8 * i);
    return value;
}

inline void writeFile(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

class PipelineCache : public testing::Test {
  protected:
    fs::path cacheHome() const { return dir_ / "cache"; }
    fs::path folder() const { return cacheHome() / "crystals"; }

    // crystals headless on lavapipe, 64x36, with XDG_CACHE_HOME in the test's folder.
    RunResult run(std::vector<std::string> extra = {}, Env env = {}) {
        std::vector<std::string> args = {CRYSTALS_BIN, "--headless", "--validate",
                                         "--gpu",      "llvmpipe",   "--size",
                                         "64x36",      "--out",      (dir_ / "out.png").string()};
        args.insert(args.end(), extra.begin(), extra.end());
        env.try_emplace("XDG_CACHE_HOME", cacheHome().string());
        const fs::path log = dir_ / ("run" + std::to_string(runs_++) + ".log");
        const int status = crystals::test::run(args, {.cwd = dir_.path(), .log = log, .env = env});
        return {status, readFile(log)};
    }

    // The files of `where`: after a run, the one cache file and no temporary left.
    static std::vector<fs::path> filesIn(const fs::path& where) {
        std::vector<fs::path> found;
        if (fs::is_directory(where))
            for (const auto& entry : fs::directory_iterator(where)) found.push_back(entry.path());
        return found;
    }

    // A first run: the cache file it wrote, checked whole.
    fs::path firstRun() {
        const RunResult first = run();
        EXPECT_EQ(first.status, 0) << first.log;
        const auto files = filesIn(folder());
        EXPECT_EQ(files.size(), 1u) << "one cache file, no temporary left";
        if (files.empty()) return {};
        EXPECT_NE(first.log.find("pipeline cache: wrote \"" + files[0].string() + "\""),
                  std::string::npos)
            << first.log;
        expectValid(files[0]);
        good_ = readFile(files[0]);
        return files[0];
    }

    // The header is the one the file's name promises: pipelines-VENDOR-DEVICE-UUID.bin.
    static void expectValid(const fs::path& file) {
        const std::string bytes = readFile(file);
        ASSERT_GE(bytes.size(), 32u) << file;
        EXPECT_GE(littleEndian32(bytes, 0), 32u) << "headerSize";
        EXPECT_LE(littleEndian32(bytes, 0), bytes.size()) << "headerSize";
        EXPECT_EQ(littleEndian32(bytes, 4), 1u) << "VK_PIPELINE_CACHE_HEADER_VERSION_ONE";
        char expected[128];
        std::snprintf(expected, sizeof expected, "pipelines-%x-%x-", littleEndian32(bytes, 8),
                      littleEndian32(bytes, 12));
        std::string name = expected;
        for (size_t i = 16; i < 32; ++i) {
            std::snprintf(expected, sizeof expected, "%02x", unsigned(uint8_t(bytes[i])));
            name += expected;
        }
        EXPECT_EQ(file.filename().string(), name + ".bin");
    }

    // The first run's cache spoilt by `spoil` at its name: the next run warns once, naming the
    // file and `problem`, succeeds, and leaves the good cache in its place.
    void expectIgnoredAndReplaced(const std::function<std::string(std::string)>& spoil,
                                  const std::string& problem) {
        const fs::path file = firstRun();
        ASSERT_FALSE(file.empty());
        writeFile(file, spoil(good_));
        const RunResult second = run();
        EXPECT_EQ(second.status, 0) << second.log;
        EXPECT_EQ(count(second.log, "[warning]"), 1u) << second.log;
        EXPECT_NE(second.log.find("pipeline cache \"" + file.string() + "\" ignored"),
                  std::string::npos)
            << second.log;
        EXPECT_NE(second.log.find(problem), std::string::npos) << second.log;
        EXPECT_NE(second.log.find("pipeline cache: wrote"), std::string::npos) << second.log;
        EXPECT_EQ(filesIn(folder()).size(), 1u);
        EXPECT_EQ(readFile(file), good_) << "the good cache written again";
    }

    std::string good_;  // what the first run wrote
    crystals::test::TempDir dir_;
    int runs_ = 0;
};

}  // namespace crystals::test::cache
