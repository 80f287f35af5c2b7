// --out as PNG, in-process on real files: one PNG's destination is resolved once, when the
// output is made (a link repointed later does not move it, a descriptor is checked then), while
// each file of a pattern is resolved when it is written, so that the file policy
// (docs/architecture.md, "File outputs") holds for every frame's own name.
#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "app/headless/frame_output.hpp"
#include "cli/output_target.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "support/captured_log.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using crystals::FrameOutput;

constexpr uint32_t kSide = 2;
const std::vector<uint8_t> kPixels(kSide* kSide * 4, 200);

std::string readAll(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

bool isPng(const std::string& bytes) {
    return bytes.starts_with("\x89PNG\r\n\x1a\n");
}

crystals::OutputTarget target(const std::string& out) {
    return crystals::parseOutputTarget(out, "--out");
}

void write(const FrameOutput& output, uint32_t frame) {
    output.write(frame, kSide, kSide, kPixels, false);
}

struct FrameOutputTest : testing::Test {
    crystals::test::TempDir dir;
    crystals::test::CapturedLog captured{crystals::LogLevel::Info};
    const crystals::Log& log = captured.log();

    std::string logged() const { return captured.text(); }
};

TEST_F(FrameOutputTest, OnePngIsTheLastFrameOnly) {
    const FrameOutput three(target((dir / "last.png").string()), 3, log);
    EXPECT_FALSE(three.wants(0));
    EXPECT_FALSE(three.wants(1));
    EXPECT_TRUE(three.wants(2));
    const FrameOutput unknown(target((dir / "never.png").string()), std::nullopt, log);
    EXPECT_FALSE(unknown.wants(0));
    EXPECT_FALSE(unknown.wants(41));

    write(three, 2);
    EXPECT_TRUE(isPng(readAll(dir / "last.png")));
    EXPECT_NE(logged().find("wrote " + (dir / "last.png").string()), std::string::npos) << logged();
    EXPECT_FALSE(fs::exists(dir / "never.png"));  // checked (a probe made and removed), not made
}

// The link was followed when the output was made: repointing it mid-run moves nothing.
TEST_F(FrameOutputTest, OnePngKeepsTheDestinationResolvedAtTheStart) {
    { std::ofstream(dir / "first.txt") << "first"; }
    { std::ofstream(dir / "second.txt") << "second"; }
    fs::create_symlink("first.txt", dir / "shot.png");
    const FrameOutput output(target((dir / "shot.png").string()), 1, log);

    fs::remove(dir / "shot.png");
    fs::create_symlink("second.txt", dir / "shot.png");
    write(output, 0);
    EXPECT_TRUE(isPng(readAll(dir / "first.txt")));
    EXPECT_EQ(readAll(dir / "second.txt"), "second");
    EXPECT_TRUE(fs::is_symlink(dir / "shot.png"));
}

TEST_F(FrameOutputTest, OnePngRefusedBeforeAnyFrame) {
    const std::string missing = (dir / "no-such-folder" / "shot.png").string();
    try {
        FrameOutput output(target(missing), 1, log);
        FAIL() << "made an output in a missing folder";
    } catch (const crystals::Error& e) {
        EXPECT_NE(std::string(e.what()).find("cannot write \"" + missing + "\": folder"),
                  std::string::npos)
            << e.what();
    }
    fs::create_symlink("nothing-there", dir / "dangling.png");
    try {
        FrameOutput output(target((dir / "dangling.png").string()), 1, log);
        FAIL() << "made an output through a link to nothing";
    } catch (const crystals::Error& e) {
        EXPECT_NE(std::string(e.what()).find("a symbolic link to a missing file"),
                  std::string::npos)
            << e.what();
    }
}

// A descriptor is checked once, when the output is made, and written through at the end.
TEST_F(FrameOutputTest, DescriptorOutputIsResolvedOnce) {
    std::array<int, 2> pipe{};
    ASSERT_EQ(::pipe2(pipe.data(), O_CLOEXEC), 0);
    const std::string name = "/dev/fd/" + std::to_string(pipe[1]);
    {
        const FrameOutput output(target(name), 1, log);
        EXPECT_TRUE(output.wants(0));
        write(output, 0);  // a 2x2 PNG fits in the pipe: no reader needed meanwhile
    }
    ::close(pipe[1]);
    std::string bytes;
    std::array<char, 4096> chunk{};
    for (ssize_t n; (n = ::read(pipe[0], chunk.data(), chunk.size())) > 0;)
        bytes.append(chunk.data(), size_t(n));
    ::close(pipe[0]);
    EXPECT_TRUE(isPng(bytes));
    EXPECT_NE(logged().find("wrote " + name), std::string::npos) << logged();

    const int closed = ::dup(0);
    ASSERT_GE(closed, 0);
    ::close(closed);
    try {
        FrameOutput output(target("/dev/fd/" + std::to_string(closed)), 1, log);
        FAIL() << "made an output to a closed descriptor";
    } catch (const crystals::Error& e) {
        EXPECT_NE(std::string(e.what()).find("is not open"), std::string::npos) << e.what();
    }
}

// Each frame names a new file: its own link is looked at when that frame is written.
TEST_F(FrameOutputTest, PatternResolvesEachFrameItsOwnFile) {
    const std::string pattern = (dir / "f-%02d.png").string();
    const FrameOutput output(target(pattern), std::nullopt, log, 7);
    EXPECT_TRUE(output.wants(0));
    EXPECT_TRUE(output.wants(123));
    EXPECT_FALSE(fs::exists(dir / "f-07.png"));  // the first file was checked, not made

    { std::ofstream(dir / "target.txt") << "old"; }
    fs::create_symlink("target.txt", dir / "f-08.png");   // planted after the start
    fs::create_symlink("nowhere.txt", dir / "f-09.png");  // a link to nothing
    write(output, 7);
    write(output, 8);
    EXPECT_TRUE(isPng(readAll(dir / "f-07.png")));
    EXPECT_TRUE(fs::is_symlink(dir / "f-08.png"));  // kept, its target replaced
    EXPECT_TRUE(isPng(readAll(dir / "target.txt")));
    try {
        write(output, 9);
        FAIL() << "wrote through a link to nothing";
    } catch (const crystals::Error& e) {
        EXPECT_NE(std::string(e.what()).find("f-09.png\": a symbolic link to a missing file"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_FALSE(fs::exists(dir / "nowhere.txt"));

    output.finish(2);
    EXPECT_NE(logged().find("wrote 2 frames as " + pattern), std::string::npos) << logged();
    EXPECT_EQ(logged().find("wrote " + (dir / "f-07.png").string()), std::string::npos)
        << "a pattern's files are named in one line at the end";
}

TEST_F(FrameOutputTest, PatternRefusesAFirstFileThatCannotBeMade) {
    fs::create_directory(dir / "f-03.png");
    try {
        FrameOutput output(target((dir / "f-%02d.png").string()), std::nullopt, log, 3);
        FAIL() << "made a pattern whose first file is a folder";
    } catch (const crystals::Error& e) {
        EXPECT_NE(std::string(e.what()).find("f-03.png\": it is a folder"), std::string::npos)
            << e.what();
    }
    EXPECT_NO_THROW({ const FrameOutput next(target((dir / "f-%02d.png").string()), 3, log, 4); });
}

}  // namespace
