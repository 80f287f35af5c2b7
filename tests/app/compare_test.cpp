// `crystals --compare` on real lavapipe renders and the committed goldens: a matching render,
// a wrong golden (exit 1, a heat map showing the change), the tolerance options, folders with a
// missing file and another size, usage errors (exit 2), and what drew a picture in its text
// chunks: present, free of anything that changes between runs, and printed when pixels differ.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/png.hpp"
#include "io/png_text.hpp"
#include "support/expect_contains.hpp"
#include "support/image_compare.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

const fs::path kGoldens = CRYSTALS_GOLDEN_DIR;

class Compare : public testing::Test {
  protected:
    // The golden case blur (--effects blur at 320x180) and invert, rendered once for the suite.
    static void SetUpTestSuite() {
        suite_ = new TempDir();
        render(suite_->path() / "blur.png", {"--effects", "blur"});
        render(suite_->path() / "invert.png", {"--effects", "invert"});
    }
    static void TearDownTestSuite() {
        delete suite_;
        suite_ = nullptr;
    }
    static void render(const fs::path& out, std::vector<std::string> args,
                       const std::string& size = "320x180") {
        std::vector<std::string> argv = {CRYSTALS_BIN, "--headless", "--validate",
                                         "--gpu",      "llvmpipe",   "--size",
                                         size,         "--out",      out.string()};
        argv.insert(argv.end(), args.begin(), args.end());
        ASSERT_EQ(run(argv, {.log = out.string() + ".log"}), 0) << readFile(out.string() + ".log");
    }
    static fs::path rendered(const char* name) { return suite_->path() / name; }

    Captured compare(std::vector<std::string> args) {
        args.insert(args.begin(), {CRYSTALS_BIN, "--compare"});
        return capture(args, {.cwd = work()});
    }
    const fs::path& work() const { return dir_.path(); }

    static TempDir* suite_;
    TempDir dir_;
};
TempDir* Compare::suite_ = nullptr;

TEST_F(Compare, RenderMatchesItsGoldenAndAWrongGoldenFailsWithAHeatMap) {
    const Captured ok = compare({(kGoldens / "blur.png").string(), rendered("blur.png").string()});
    EXPECT_EQ(ok.status, 0) << ok.out << ok.err;
    EXPECT_CONTAINS(ok.out, "match    blur.png: PSNR ");
    EXPECT_CONTAINS(ok.out, "0 of 1 differ");

    const Captured bad = compare(
        {(kGoldens / "invert.png").string(), rendered("blur.png").string(), "--diff", "heat"});
    EXPECT_EQ(bad.status, 1) << bad.out << bad.err;
    EXPECT_CONTAINS(bad.out, "DIFFERS  blur.png: PSNR ");
    const Image heat = loadPng(work() / "heat" / "blur.diff.png");
    ASSERT_EQ(heat.width, 320u);
    ASSERT_EQ(heat.height, 180u);
    // Inverted colours: nearly every pixel beyond the threshold, drawn yellow to red.
    size_t beyond = 0;
    for (size_t i = 0; i < heat.rgba.size(); i += 4)
        beyond += heat.rgba[i] == 255 && heat.rgba[i + 2] == 0;
    EXPECT_GT(beyond, 320u * 180u * 9 / 10);
}

TEST_F(Compare, TheToleranceOptionsMoveTheVerdict) {
    const Image actual = loadPng(rendered("blur.png"));
    const Image brighter = shifted(actual, 3);
    crystals::writePng(work() / "shifted.png", brighter.width, brighter.height, brighter.rgba,
                       false);
    const std::string golden = (kGoldens / "blur.png").string();
    EXPECT_EQ(compare({golden, "shifted.png"}).status, 1);  // 3 levels: below 45 dB
    EXPECT_EQ(compare({golden, "shifted.png", "--min-psnr", "35"}).status, 0);
    const std::string render = rendered("blur.png").string();
    const Captured strict =
        compare({golden, render, "--pixel-threshold", "1", "--max-differing", "0"});
    EXPECT_EQ(strict.status, 1) << strict.out;
    EXPECT_CONTAINS(strict.out, "over 1 (max 0%)");
}

TEST_F(Compare, FoldersByNameWithAMissingFileAndAnotherSize) {
    fs::create_directories(work() / "e");
    fs::create_directories(work() / "a");
    fs::copy(kGoldens / "blur.png", work() / "e" / "blur.png");
    fs::copy(kGoldens / "first_frame.png", work() / "e" / "first_frame.png");
    fs::copy(kGoldens / "copy.png", work() / "e" / "copy.png");
    fs::copy(rendered("blur.png"), work() / "a" / "blur.png");
    render(work() / "a" / "first_frame.png", {}, "160x90");
    fs::copy(rendered("invert.png"), work() / "a" / "extra.png");
    const Captured r = compare({"e", "a"});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_CONTAINS(r.out, "match    blur.png");
    EXPECT_CONTAINS(r.out, "MISSING  copy.png: only in EXPECTED");
    EXPECT_CONTAINS(r.out, "MISSING  extra.png: only in ACTUAL");
    EXPECT_CONTAINS(r.out, "DIFFERS  first_frame.png: size 160x90, expected 320x180");
    EXPECT_CONTAINS(r.out, "3 of 4 differ or are missing");
}

TEST_F(Compare, UsageErrorsExitWithTwo) {
    const std::string g = (kGoldens / "blur.png").string();
    const std::vector<std::vector<std::string>> cases = {
        {g},
        {g, g, "--headless"},
        {"none1.png", "none2.png"},
        {g, kGoldens.string()},
        {g, g, "--min-psnr", "loud"},
        {g, g, "--max-differing", "101"},
        {"--compare=" + g, g},
    };
    for (const auto& args : cases) {
        const Captured r = compare(args);
        EXPECT_EQ(r.status, 2) << args.back() << ": " << r.out << r.err;
        EXPECT_CONTAINS(r.err, "Try 'crystals --help'");
    }
    const Captured diff = capture({CRYSTALS_BIN, "--diff", "d"});
    EXPECT_EQ(diff.status, 2);
    EXPECT_CONTAINS(diff.err, "--diff: for --compare EXPECTED ACTUAL");
}

// What drew a frame, in its text chunks: the options, the device and the driver; nothing of the
// run (its folder, the time): a piece starting at the frame writes the same bytes.
TEST_F(Compare, FramesSayWhatDrewThemAndStayTheSameBytes) {
    const std::vector<std::string> args = {"--events", "F@0", "--fov", "50", "--effects", "blur"};
    auto whole = args;
    whole.insert(whole.end(), {"--frames", "2"});
    render(work() / "f-%d.png", whole, "160x90");
    fs::create_directories(work() / "piece");
    auto piece = args;
    piece.insert(piece.end(), {"--first-frame", "1", "--frames", "1"});
    render(work() / "piece" / "f-%d.png", piece, "160x90");
    const std::string bytes = readFile(work() / "f-1.png");
    EXPECT_EQ(bytes, readFile(work() / "piece" / "f-1.png"));

    std::map<std::string, std::string> fields;
    for (const auto& f : crystals::readTextChunks(std::as_bytes(std::span(bytes))))
        fields[f.key] = f.value;
    EXPECT_EQ(fields["Software"].rfind("crystals ", 0), 0u) << fields["Software"];
    EXPECT_EQ(fields["crystals.frame"], "1");
    EXPECT_EQ(fields["crystals.size"], "160x90");
    EXPECT_EQ(fields["crystals.events"], "F@0");
    EXPECT_EQ(fields["crystals.effects"], "blur");
    EXPECT_EQ(fields["crystals.fov"], "50");
    EXPECT_EQ(fields["crystals.msaa"], "1");
    EXPECT_EQ(fields["crystals.camera"], "default");
    EXPECT_EQ(fields["crystals.assets"], "built-in");
    EXPECT_CONTAINS(fields["crystals.device"], "llvmpipe");
    EXPECT_EQ(fields["crystals.device-type"], "cpu");
    EXPECT_CONTAINS(fields["crystals.driver"], "Mesa");
    EXPECT_FALSE(fields["crystals.cpu-features"].empty());
    for (const auto& [key, value] : fields) {
        EXPECT_EQ(value.find(work().string()), std::string::npos) << key << ": " << value;
        EXPECT_EQ(value.find('/'), std::string::npos) << key << ": " << value;
    }
}

TEST_F(Compare, TheFieldsThatDifferArePrintedWhenPixelsDiffer) {
    const Captured r = compare({rendered("blur.png").string(), rendered("invert.png").string()});
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_CONTAINS(r.out, "crystals.effects: expected \"blur\", actual \"invert\"");
    EXPECT_EQ(r.out.find("crystals.device:"), std::string::npos) << r.out;  // the same device
}

}  // namespace
