// crystals-assetgen itself: it writes exactly the files the build lists, the same bytes on every
// run and with any number of threads (and the same as the build's copy), and it fails with a
// message naming the path when it cannot write.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

struct Outcome {
    int status = -1;
    std::string output;  // stdout, then stderr
};

// crystals-assetgen with `arguments`, run in `cwd`.
Outcome run(const fs::path& cwd, std::vector<std::string> arguments) {
    arguments.insert(arguments.begin(), CRYSTALS_ASSETGEN);
    const crystals::test::Captured c = crystals::test::capture(arguments, {.cwd = cwd});
    return {c.status, c.out + c.err};
}

std::vector<std::string> listedFiles() {
    std::vector<std::string> files;
    std::stringstream list(CRYSTALS_ASSET_FILES);
    for (std::string f; std::getline(list, f, ',');) files.push_back(f);
    return files;
}

std::string contents(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// Every regular file under `root`, relative to it.
std::set<std::string> filesUnder(const fs::path& root) {
    std::set<std::string> out;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        if (entry.is_regular_file()) out.insert(fs::relative(entry.path(), root).string());
    }
    return out;
}

class Generator : public ::testing::Test {
  protected:
    Outcome run(std::vector<std::string> arguments) const {
        return ::run(dir_, std::move(arguments));
    }
    crystals::test::TempDir tempDir_;
    const fs::path dir_ = tempDir_.path();
};

TEST_F(Generator, WritesTheListedFilesTheSameWayEveryTime) {
    const fs::path a = dir_ / "a", b = dir_ / "b";
    const Outcome first = run({a});
    ASSERT_EQ(first.status, 0) << first.output;
    std::printf("%s", first.output.c_str());
    const Outcome second = run({b, "--threads", "1"});
    ASSERT_EQ(second.status, 0) << second.output;
    std::printf("%s", second.output.c_str());

    const std::vector<std::string> listed = listedFiles();
    EXPECT_EQ(filesUnder(a), std::set<std::string>(listed.begin(), listed.end()))
        << "the generator's files and CRYSTALS_ASSET_FILES differ (or a temporary file is left)";
    for (const std::string& f : listed) {
        const std::string bytes = contents(a / f);
        EXPECT_FALSE(bytes.empty()) << f;
        EXPECT_EQ(bytes, contents(b / f)) << f << " differs between runs";
        EXPECT_EQ(bytes, contents(fs::path(CRYSTALS_ARCHIVE_DIR) / f))
            << f << " differs from the build's copy";
    }
    // Running again over existing files replaces them with the same bytes.
    const Outcome again = run({a, "--threads", "3"});
    ASSERT_EQ(again.status, 0) << again.output;
    for (const std::string& f : listed) EXPECT_EQ(contents(a / f), contents(b / f)) << f;
    EXPECT_EQ(filesUnder(a).size(), listed.size());
}

TEST_F(Generator, NamesTheFolderItCannotCreate) {
    const fs::path blocker = dir_ / "blocker";
    std::ofstream(blocker) << "a file, not a folder";
    const fs::path out = blocker / "out";
    const Outcome r = run({out});
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find(out.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
}

TEST_F(Generator, NamesTheFileItCannotWrite) {
    // A folder where a mesh should go: the final rename fails, and the message names that file.
    const fs::path target = dir_ / "meshes" / "emerald.obj";
    fs::create_directories(target / "in-the-way");
    const Outcome r = run({dir_});
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find(target.string()), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "meshes" / "emerald.obj.tmp")) << "temporary file left behind";
}

TEST_F(Generator, RejectsABadCommandLine) {
    EXPECT_EQ(run({}).status, 2);
    EXPECT_EQ(run({dir_, "--threads", "0"}).status, 2);
    EXPECT_EQ(run({dir_, "extra"}).status, 2);
    const Outcome r = run({});
    EXPECT_NE(r.output.find("usage"), std::string::npos) << r.output;
}

}  // namespace
