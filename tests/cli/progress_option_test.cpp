// --progress PERIOD and CRYSTALS_PROGRESS (cli/progress_option.hpp): seconds or frames, every
// other value refused naming the option or the variable and what it expected; the option wins
// over the variable, which only headless runs read; the window refuses the option.
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "cli/options.hpp"
#include "support/parse_options.hpp"

namespace crystals {
namespace {

using test::errorOf;
using test::parse;

constexpr const char* kExpected =
    "expected a period: seconds as 10s or 0.5s (more than 0, at most 86400) or frames as 50f "
    "(an integer >= 1)";

TEST(ProgressOption, NotAskedByDefault) {
    EXPECT_FALSE(parse({"--headless"}).progress);
}

TEST(ProgressOption, SecondsAndFrames) {
    Options o = parse({"--headless", "--progress", "10s"});
    ASSERT_TRUE(o.progress);
    EXPECT_EQ(o.progress->unit, ProgressPeriod::Unit::Seconds);
    EXPECT_DOUBLE_EQ(o.progress->seconds, 10.0);
    o = parse({"--headless", "--progress=0.5s"});
    EXPECT_DOUBLE_EQ(o.progress->seconds, 0.5);
    o = parse({"--benchmark", "--progress", "86400s"});
    EXPECT_DOUBLE_EQ(o.progress->seconds, 86400.0);
    o = parse({"--headless", "--progress", "50f"});
    EXPECT_EQ(o.progress->unit, ProgressPeriod::Unit::Frames);
    EXPECT_EQ(o.progress->frames, 50u);
    o = parse({"--headless", "--progress", "4294967295f"});
    EXPECT_EQ(o.progress->frames, 4294967295u);
}

TEST(ProgressOption, BadPeriodsNameTheOptionAndWhatItExpected) {
    for (const char* bad : {"0s", "0f", "-1s", "-2f", "10", "ten", "s", "f", "", "1.5f", "2 f",
                            "nans", "infs", "86401s", "4294967296f", "10m", "5S"}) {
        EXPECT_EQ(errorOf({"--headless", "--progress", bad}),
                  std::string("--progress: ") + kExpected + ", got \"" + bad + "\"")
            << bad;
    }
    EXPECT_EQ(errorOf({"--headless", "--progress"}), "--progress: missing value (expected PERIOD)");
}

TEST(ProgressOption, TheWindowRefusesIt) {
    EXPECT_EQ(errorOf({"--progress", "10s"}),
              "--progress: for --headless and --benchmark runs (the window shows frames/s in its "
              "title and overlay)");
}

TEST(ProgressVariable, AppliesWithoutTheOption) {
    Options o = parse({"--headless"});
    applyProgressVariable(o, "25f");
    ASSERT_TRUE(o.progress);
    EXPECT_EQ(o.progress->frames, 25u);
}

TEST(ProgressVariable, UnsetOrEmptyAsksNothing) {
    Options o = parse({"--headless"});
    applyProgressVariable(o, nullptr);
    EXPECT_FALSE(o.progress);
    applyProgressVariable(o, "");
    EXPECT_FALSE(o.progress);
}

TEST(ProgressVariable, TheOptionWins) {
    Options o = parse({"--headless", "--progress", "3f"});
    applyProgressVariable(o, "1s");
    EXPECT_EQ(o.progress->unit, ProgressPeriod::Unit::Frames);
    EXPECT_EQ(o.progress->frames, 3u);
    applyProgressVariable(o, "bad");  // not read at all: the command line decides
    EXPECT_EQ(o.progress->frames, 3u);
}

// Judged only by the runs it applies to: the window, --export-assets and --list-gpus do not
// read it, so a bad value does not refuse them.
TEST(ProgressVariable, OnlyHeadlessRunsReadIt) {
    using Args = std::vector<const char*>;
    for (const Args& args : {Args{}, Args{"--export-assets", "out"}, Args{"--list-gpus"}}) {
        Options o = parseOptions(args);
        EXPECT_FALSE(progressVariableApplies(o)) << (args.empty() ? "window" : args.front());
        EXPECT_NO_THROW(applyProgressVariable(o, "bogus"));
        EXPECT_FALSE(o.progress);
    }
    for (const Args& args : {Args{"--headless"}, Args{"--benchmark"}}) {
        Options o = parseOptions(args);
        EXPECT_TRUE(progressVariableApplies(o)) << args.front();
        EXPECT_THROW(applyProgressVariable(o, "bogus"), UsageError) << args.front();
    }
}

TEST(ProgressVariable, ABadValueNamesTheVariable) {
    Options o = parse({"--headless"});
    try {
        applyProgressVariable(o, "0s");
        ADD_FAILURE() << "accepted CRYSTALS_PROGRESS=0s";
    } catch (const UsageError& e) {
        EXPECT_EQ(std::string(e.what()),
                  std::string("CRYSTALS_PROGRESS: ") + kExpected + ", got \"0s\"");
    }
}

}  // namespace
}  // namespace crystals
