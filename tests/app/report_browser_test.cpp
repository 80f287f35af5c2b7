// The report of `crystals --compare --report` in a real browser: Debian's chromium, headless,
// loads index.html from file:// (no network), and its DOM says what the page shows (the page's
// script writes it into <html>'s attributes): every row, every image loaded, no script error.
// A screenshot shows the rows' colours, the pictures and the slider's line. The screenshot is
// copied to $CRYSTALS_REPORT_SCREENSHOT when that is set, to look at.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "support/expect_contains.hpp"
#include "support/image_compare.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

// chromium headless, a profile of its own in the test's folder; root needs --no-sandbox.
std::vector<std::string> chromium(const fs::path& work, std::vector<std::string> args) {
    std::vector<std::string> argv = {"chromium",
                                     "--headless",
                                     "--no-sandbox",
                                     "--disable-gpu",
                                     "--no-first-run",
                                     "--hide-scrollbars",
                                     "--user-data-dir=" + (work / "profile").string()};
    argv.insert(argv.end(), args.begin(), args.end());
    return argv;
}

std::string attribute(const std::string& dom, const std::string& name) {
    std::smatch m;
    if (!std::regex_search(dom, m, std::regex(name + "=\"([^\"]*)\""))) return "(missing)";
    return m[1];
}

// Pixels of one colour, within 8 levels in each channel.
size_t count(const Image& image, int r, int g, int b) {
    size_t n = 0;
    for (size_t i = 0; i < image.rgba.size(); i += 4)
        n += std::abs(image.rgba[i] - r) <= 8 && std::abs(image.rgba[i + 1] - g) <= 8 &&
             std::abs(image.rgba[i + 2] - b) <= 8;
    return n;
}

TEST(ReportBrowser, ChromiumShowsEveryRowAndImage) {
    ASSERT_EQ(output({"sh", "-c", "command -v chromium"}).empty(), false)
        << "chromium is missing: scripts/lib/common.sh lists it (sudo apt-get install chromium)";
    const TempDir dir;
    const fs::path work = dir.path(), goldens = CRYSTALS_GOLDEN_DIR;
    fs::create_directories(work / "e");
    fs::create_directories(work / "a");
    fs::copy(goldens / "invert.png", work / "e" / "blur.png");  // a wrong golden
    fs::copy(goldens / "copy.png", work / "e" / "copy.png");
    fs::copy(goldens / "first_frame.png", work / "a" / "copy.png");  // the same picture
    fs::copy(goldens / "blur.png", work / "a" / "blur.png");
    fs::copy(goldens / "msaa4.png", work / "a" / "msaa4.png");  // only in ACTUAL
    const int status = run({CRYSTALS_BIN, "--compare", "e", "a", "--report", "report"},
                           {.cwd = work, .log = work / "compare.log"});
    ASSERT_EQ(status, 1) << readFile(work / "compare.log");
    const fs::path page = work / "report" / "index.html";
    EXPECT_CONTAINS(readFile(work / "report" / "junit.xml"), "tests=\"3\" failures=\"2\"");
    EXPECT_CONTAINS(readFile(work / "report" / "results.json"), "\"verdict\": \"missing\"");

    const Captured dom = capture(
        chromium(work, {"--virtual-time-budget=2000", "--dump-dom", "file://" + page.string()}), {},
        120.0);
    ASSERT_EQ(dom.status, 0) << dom.err;
    EXPECT_EQ(attribute(dom.out, "data-state"), "ready") << dom.out.substr(0, 400);
    EXPECT_EQ(attribute(dom.out, "data-rows"), "3");
    EXPECT_EQ(attribute(dom.out, "data-failures"), "2");
    EXPECT_EQ(attribute(dom.out, "data-script-errors"), "0");
    EXPECT_EQ(attribute(dom.out, "data-images-broken"), "0");
    // Two rows of expected, actual, heat map, flip and slide (2) and one actual alone.
    EXPECT_EQ(attribute(dom.out, "data-images-loaded"), "13");
    // Failures first: blur (DIFFERS), msaa4 (MISSING), then copy (match).
    const size_t blur = dom.out.find("data-name=\"blur.png\""),
                 msaa = dom.out.find("data-name=\"msaa4.png\""),
                 copy = dom.out.find("data-name=\"copy.png\"");
    EXPECT_LT(blur, msaa);
    EXPECT_LT(msaa, copy);
    EXPECT_NE(copy, std::string::npos);

    const fs::path shot = work / "shot.png";
    const Captured taken =
        capture(chromium(work, {"--window-size=1200,1400", "--screenshot=" + shot.string(),
                                "file://" + page.string()}),
                {}, 120.0);
    ASSERT_EQ(taken.status, 0) << taken.err;
    const Image image = loadPng(shot);
    EXPECT_EQ(image.width, 1200u);
    EXPECT_EQ(image.height, 1400u);
    EXPECT_GT(count(image, 0xdd, 0x22, 0x22), 500u);  // the failures' red bars and verdicts
    EXPECT_GT(count(image, 0x22, 0xaa, 0x22), 500u);  // the match's green bar
    EXPECT_GT(count(image, 0xff, 0x00, 0xff), 100u);  // the slider's line over the pictures
    if (const char* keep = std::getenv("CRYSTALS_REPORT_SCREENSHOT"))
        fs::copy_file(shot, keep, fs::copy_options::overwrite_existing);
}

}  // namespace
