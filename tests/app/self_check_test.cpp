// `crystals --self-check` on lavapipe: the references built into the program pass (with a
// report), their stages are those of tests/render, and references altered on purpose (a
// reduced copy of tests/render read with --references) fail with the first stage that differs
// named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/png.hpp"
#include "support/expect_contains.hpp"
#include "support/image_compare.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

const fs::path kRender = fs::path(CRYSTALS_GOLDEN_DIR).parent_path();

TEST(SelfCheck, TheBuiltInReferencesPassOnLavapipe) {
    const TempDir dir;
    const Captured r = capture(
        {CRYSTALS_BIN, "--self-check", "--gpu", "llvmpipe", "--validate", "--report", "report"},
        {.cwd = dir.path()});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_CONTAINS(r.out, "match    overlay_torus_knot.png");
    EXPECT_CONTAINS(r.out, "self-check: 0 of 14 cases differ on llvmpipe");
    EXPECT_CONTAINS(r.out, ": PASSED");
    EXPECT_CONTAINS(readFile(dir.path() / "report" / "junit.xml"), "tests=\"14\" failures=\"0\"");
    // The embedded cases and stages are tests/render's.
    const std::string embedded = output({CRYSTALS_BIN, "--self-check", "--list-stages"});
    EXPECT_EQ(embedded, output({CRYSTALS_BIN, "--self-check", "--list-stages", "--references",
                                kRender.string()}));
    EXPECT_CONTAINS(embedded,
                    "overlay_torus_knot invert goldens/stages/overlay_torus_knot.invert.png");
}

// The invert effect "broken": its references (invert.png, invert_blur.png) made 10 levels
// brighter. invert differs at its last stage, invert_blur at its middle one, first_frame passes.
TEST(SelfCheck, AnAlteredReferenceFailsNamingTheStage) {
    const TempDir dir;
    const fs::path refs = dir.path() / "refs";
    fs::create_directories(refs / "goldens");
    std::ofstream(refs / "golden_cases.txt")
        << "# three cases\nfirst_frame:\ninvert: --effects invert\n"
           "invert_blur: --effects invert,blur\n";
    for (const char* name : {"first_frame.png", "invert.png", "invert_blur.png"})
        fs::copy(kRender / "goldens" / name, refs / "goldens" / name);
    for (const char* name : {"invert.png", "invert_blur.png"}) {
        const Image brighter = shifted(loadPng(refs / "goldens" / name), 10);
        crystals::writePng(refs / "goldens" / name, brighter.width, brighter.height, brighter.rgba,
                           false);
    }
    const Captured r = capture({CRYSTALS_BIN, "--self-check", "--gpu", "llvmpipe", "--references",
                                refs.string(), "--diff", "heat"},
                               {.cwd = dir.path()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_CONTAINS(r.out, "match    first_frame.png");
    EXPECT_CONTAINS(r.out, "DIFFERS  invert.png");
    EXPECT_CONTAINS(r.out, "first differing stage: invert, the last (scene -> invert)");
    EXPECT_CONTAINS(r.out, "DIFFERS  invert_blur.png");
    EXPECT_CONTAINS(r.out, "first differing stage: invert (scene -> invert -> blur)");
    EXPECT_CONTAINS(r.out, "self-check: 2 of 3 cases differ");
    EXPECT_CONTAINS(r.out, ": FAILED");
    EXPECT_TRUE(fs::exists(dir.path() / "heat" / "invert_blur.diff.png"));

    fs::remove(refs / "goldens" / "first_frame.png");  // a reference missing: that case fails
    const Captured missing =
        capture({CRYSTALS_BIN, "--self-check", "--references", refs.string()}, {.cwd = dir.path()});
    EXPECT_EQ(missing.status, 1);
    EXPECT_CONTAINS(missing.out, "MISSING  first_frame.png: only in ACTUAL");
}

TEST(SelfCheck, UsageErrors) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"--self-check", "--headless"},
          {"--self-check", "--effects", "blur"},
          {"--list-stages"},
          {"--references", "x"}}) {
        std::vector<std::string> argv = {CRYSTALS_BIN};
        argv.insert(argv.end(), args.begin(), args.end());
        const Captured r = capture(argv);
        EXPECT_EQ(r.status, 2) << args.back() << ": " << r.err;
    }
}

}  // namespace
