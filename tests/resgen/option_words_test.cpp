// resgen's commands and glslbake parse by option tables (core/command_line.hpp), as crystals
// does: the same mistake is refused in the same words by every command, exit status 2, with the
// command's usage.
#include <gtest/gtest.h>

#include "tool_support.hpp"

namespace {

using namespace resgentest;

const std::string glslbake = GLSLBAKE_EXE;

struct Case {
    std::vector<std::string> argv;
    std::string words;
};

void expectRefused(const std::vector<Case>& cases) {
    for (const Case& c : cases) {
        const auto r = run(c.argv);
        const std::string what = testing::PrintToString(c.argv);
        EXPECT_EQ(r.exitCode, 2) << what << "\n" << r.err;
        EXPECT_TRUE(contains(r.err, c.words)) << what << "\n" << r.err;
        EXPECT_TRUE(contains(r.err, "usage: ")) << what << "\n" << r.err;
    }
}

TEST(OptionWords, AnUnknownOption) {
    const std::string words = "unknown option \"--bogus\" (see --help)";
    expectRefused({{{resgen, "--bogus", "a.txt"}, words},
                   {{resgen, "list", "--bogus", "a.res"}, words},
                   {{resgen, "extract", "a.res", "x", "--bogus"}, words},
                   {{resgen, "unpack", "--bogus", "a.res"}, words},
                   {{resgen, "verify", "a.res", "--bogus"}, words},
                   {{resgen, "bake", "--bogus"}, words},
                   {{glslbake, "--bogus"}, words}});
}

TEST(OptionWords, AMissingValue) {
    expectRefused(
        {{{resgen, "a.txt", "-o"}, "-o: missing value (expected OUT)"},
         {{resgen, "-C"}, "-C: missing value (expected DIR)"},
         {{resgen, "extract", "a.res", "x", "-o"}, "-o: missing value (expected FILE)"},
         {{resgen, "unpack", "a.res", "-C"}, "-C: missing value (expected DIR)"},
         {{resgen, "bake", "--frag", "a.frag", "--name"}, "--name: missing value (expected NAME)"},
         {{glslbake, "--vert", "a.vert", "--name"}, "--name: missing value (expected NAME)"}});
}

TEST(OptionWords, AValueForAFlagAndAStrayArgument) {
    const std::string stray =
        "unexpected argument \"stray\" (options start with - or --; see --help)";
    expectRefused({{{resgen, "--replace=yes", "a.txt"}, "--replace: takes no value, got \"yes\""},
                   {{resgen, "bake", "stray"}, stray},
                   {{glslbake, "stray"}, stray}});
}

// After "--" every argument is a FILE or an ARCHIVE, even one that starts with '-'.
TEST(OptionWords, DoubleDashEndsTheOptions) {
    TempDir dir;
    writeFile(dir / "-o", "bytes");
    const auto packed = run({resgen, "-o", "x.res", "--", "-o"}, dir.path());
    ASSERT_EQ(packed.exitCode, 0) << packed.err;
    const auto listed = run({resgen, "list", "--", "x.res"}, dir.path());
    EXPECT_EQ(listed.exitCode, 0) << listed.err;
    EXPECT_TRUE(contains(listed.out, "-o\t5\t")) << listed.out;
}

}  // namespace
