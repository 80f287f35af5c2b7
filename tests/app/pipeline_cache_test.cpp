// The pipeline cache kept between runs (docs/portability.md#pipeline-cache), on lavapipe under
// validation with real files: written by a first run with the device's header, read by the
// next; a truncated, corrupt, foreign or oversized file ignored with one warning and replaced;
// a folder that cannot be made, a warning; --no-pipeline-cache touching nothing. Each run has
// XDG_CACHE_HOME (or HOME) in the test's own folder.
#include "pipeline_cache_fixture.hpp"

#include <sys/stat.h>

namespace fs = std::filesystem;
using namespace crystals::test::cache;
using crystals::test::readFile;

namespace {

// The good file with byte `at` set to `value`.
auto withByte(size_t at, char value) {
    return [=](std::string bad) {
        bad[at] = value;
        return bad;
    };
}

TEST_F(PipelineCache, FirstRunWritesTheDeviceHeader) {
    const fs::path file = firstRun();
    ASSERT_FALSE(file.empty());
    // Mesa's vendor ID (VK_VENDOR_ID_MESA): the header is lavapipe's own.
    EXPECT_EQ(littleEndian32(good_, 8), 0x10005u);
}

TEST_F(PipelineCache, SecondRunReadsItAndLeavesItWhenUnchanged) {
    const fs::path file = firstRun();
    ASSERT_FALSE(file.empty());
    struct stat before {};
    ASSERT_EQ(::stat(file.c_str(), &before), 0);
    const RunResult second = run();
    EXPECT_EQ(second.status, 0) << second.log;
    EXPECT_NE(second.log.find("pipeline cache: read \"" + file.string() + "\" (" +
                              std::to_string(good_.size()) + " bytes)"),
              std::string::npos)
        << second.log;
    EXPECT_EQ(second.log.find("[warning]"), std::string::npos) << second.log;
    EXPECT_EQ(second.log.find("pipeline cache: wrote"), std::string::npos) << second.log;
    struct stat after {};
    ASSERT_EQ(::stat(file.c_str(), &after), 0);
    EXPECT_EQ(after.st_ino, before.st_ino) << "not replaced: the data did not change";
}

TEST_F(PipelineCache, TruncatedIsIgnored) {
    expectIgnoredAndReplaced([](std::string good) { return good.substr(0, 20); },
                             "truncated: 20 bytes, less than the 32-byte header");
}

TEST_F(PipelineCache, EmptyIsIgnored) {
    expectIgnoredAndReplaced([](std::string) { return std::string(); }, "truncated: 0 bytes");
}

TEST_F(PipelineCache, CorruptHeaderVersionIsIgnored) {
    expectIgnoredAndReplaced(withByte(4, 2),  // headerVersion 2
                             "corrupt header: header version 2, expected 1");
}

TEST_F(PipelineCache, CorruptHeaderSizeIsIgnored) {
    expectIgnoredAndReplaced(withByte(0, 8),  // headerSize 8
                             "corrupt header: header size 8, expected at least 32");
}

TEST_F(PipelineCache, ForeignDeviceIsIgnored) {
    expectIgnoredAndReplaced(
        [](std::string bad) {
            // NVIDIA's vendor ID (0x10de), device 0x2786 (a GeForce RTX 4070).
            return bad.replace(8, 8, std::string("\xde\x10\0\0\x86\x27\0\0", 8));
        },
        "written by another device: vendor 0x10de, device 0x2786");
}

TEST_F(PipelineCache, ForeignDriverUuidIsIgnored) {
    expectIgnoredAndReplaced(
        [](std::string bad) {
            const char flipped = char(bad.at(16) ^ 0xff);  // the UUID's first byte
            return bad.replace(16, 1, 1, flipped);
        },
        "written by another driver: cache UUID");
}

TEST_F(PipelineCache, OversizedIsIgnored) {
    expectIgnoredAndReplaced(
        [](std::string bad) {
            bad.resize((32u << 20) + 1, '\0');  // a valid header, one byte over the cap
            return bad;
        },
        "too large: 33554433 bytes, over the cap of 33554432 bytes");
}

// A regular file where the cache folder would be: no folder can be made through it, whatever
// the permissions (the tests run as root).
TEST_F(PipelineCache, UnwritableFolderIsAWarning) {
    writeFile(dir_ / "plain-file", "not a folder");
    const RunResult r = run({}, {{"XDG_CACHE_HOME", (dir_ / "plain-file").string()}});
    EXPECT_EQ(r.status, 0) << r.log;
    EXPECT_EQ(count(r.log, "[warning]"), 1u) << r.log;
    EXPECT_NE(r.log.find("pipeline cache \"" + (dir_ / "plain-file/crystals/").string()),
              std::string::npos)
        << r.log;
    EXPECT_NE(r.log.find("not written: cannot create the folder \"" +
                         (dir_ / "plain-file/crystals").string() + "\": Not a directory"),
              std::string::npos)
        << r.log;
    EXPECT_TRUE(fs::exists(dir_ / "out.png")) << "the run itself went on";
}

// The XDG base directory rule: a relative XDG_CACHE_HOME is ignored for HOME/.cache, as is an
// unset one.
TEST_F(PipelineCache, WithoutAnAbsoluteXdgCacheHomeItIsUnderHome) {
    for (const std::optional<std::string>& xdg :
         {std::optional<std::string>("relative/cache"), std::optional<std::string>()}) {
        const fs::path home = dir_ / ("home" + std::to_string(runs_));
        fs::create_directory(home);
        const RunResult r = run({}, {{"XDG_CACHE_HOME", xdg}, {"HOME", home.string()}});
        EXPECT_EQ(r.status, 0) << r.log;
        const auto files = filesIn(home / ".cache/crystals");
        ASSERT_EQ(files.size(), 1u) << r.log;
        expectValid(files[0]);
        // Only crystals' own folder is judged: Mesa 25's shader cache and the 1.4.309 layer
        // write their own caches under a relative XDG_CACHE_HOME, as they choose.
        EXPECT_FALSE(fs::exists(dir_ / "relative/cache/crystals"))
            << "a relative XDG_CACHE_HOME is not used";
    }
}

TEST_F(PipelineCache, NoPipelineCacheReadsAndWritesNothing) {
    const RunResult fresh = run({"--no-pipeline-cache"});
    EXPECT_EQ(fresh.status, 0) << fresh.log;
    EXPECT_FALSE(fs::exists(folder())) << "nothing created";
    // A corrupt file at the name is neither read (no warning) nor replaced.
    const fs::path file = firstRun();
    ASSERT_FALSE(file.empty());
    writeFile(file, "corrupt");
    const RunResult off = run({"--no-pipeline-cache"});
    EXPECT_EQ(off.status, 0) << off.log;
    EXPECT_EQ(off.log.find("[warning]"), std::string::npos) << off.log;
    EXPECT_EQ(off.log.find("pipeline cache:"), std::string::npos) << off.log;
    EXPECT_EQ(readFile(file), "corrupt");
}

// Two instances at once, both writing a new cache: each renames a whole file of its own over
// the name, so the last one stays, whole, and no temporary is left.
TEST_F(PipelineCache, TwoInstancesLeaveOneWholeFile) {
    std::vector<pid_t> children;
    for (int i = 0; i < 2; ++i) {
        const fs::path out = dir_ / ("out" + std::to_string(i) + ".png");
        children.push_back(
            crystals::test::spawn({CRYSTALS_BIN, "--headless", "--validate", "--gpu", "llvmpipe",
                                   "--size", "64x36", "--out", out.string()},
                                  {.cwd = dir_.path(),
                                   .log = dir_ / ("both" + std::to_string(i) + ".log"),
                                   .env = {{"XDG_CACHE_HOME", cacheHome().string()}}}));
    }
    for (int i = 0; i < 2; ++i) {
        const std::optional<int> status = crystals::test::waitFor(children[i], 120.0);
        if (!status) crystals::test::kill(children[i]);
        EXPECT_EQ(status, std::optional<int>(0))
            << readFile(dir_ / ("both" + std::to_string(i) + ".log"));
    }
    const auto files = filesIn(folder());
    ASSERT_EQ(files.size(), 1u) << "one cache file, no temporary left";
    expectValid(files[0]);
}

}  // namespace
