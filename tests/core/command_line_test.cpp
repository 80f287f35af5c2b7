// core/command_line: the option table every program declares (crystals, resgen, glslbake).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/command_line.hpp"

namespace {

using crystals::OptionRow;
using crystals::UsageError;

struct Seen {
    std::vector<std::string> events;  // "--opt=value" or "arg", in order
};

void record(Seen& s, std::string_view value, const std::string& name) {
    s.events.push_back(name + "=" + std::string(value));
}

const OptionRow<Seen> kRows[] = {
    {"flag", 'f', nullptr, "A flag.", record},
    {"out", 'o', "PATH", "Where it goes.", record},
    {"pair", 0, "A B", "Two values.", record},
};

std::vector<std::string> parse(std::vector<std::string_view> args, bool positional) {
    Seen seen;
    if (positional)
        crystals::parseOptions(kRows, args, seen, [](Seen& s, std::string_view a) {
            s.events.push_back("arg " + std::string(a));
        });
    else
        crystals::parseOptions(kRows, args, seen);
    return seen.events;
}

std::string errorOf(std::vector<std::string_view> args, bool positional) {
    try {
        parse(args, positional);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(CommandLine, EverySpellingOfAValue) {
    EXPECT_EQ(parse({"--out", "a", "--out=b", "-o", "c", "-od", "-o=e"}, false),
              (std::vector<std::string>{"--out=a", "--out=b", "-o=c", "-o=d", "-o=e"}));
    EXPECT_EQ(parse({"-f", "--flag", "--pair", "1", "2"}, false),
              (std::vector<std::string>{"-f=", "--flag=", "--pair=1", "--pair=2"}));
}

TEST(CommandLine, PositionalArgumentsInOrderAndDoubleDashEndsOptions) {
    EXPECT_EQ(
        parse({"x", "-o", "p", "-", "y", "--", "--flag", "-o"}, true),
        (std::vector<std::string>{"arg x", "-o=p", "arg -", "arg y", "arg --flag", "arg -o"}));
}

TEST(CommandLine, RefusalsNameTheOptionAsSpelled) {
    for (bool positional : {false, true}) {
        EXPECT_EQ(errorOf({"--bogus"}, positional), "unknown option \"--bogus\" (see --help)");
        EXPECT_EQ(errorOf({"-x"}, positional), "unknown option \"-x\" (see --help)");
        EXPECT_EQ(errorOf({"-fx"}, positional), "unknown option \"-fx\" (see --help)");
        EXPECT_EQ(errorOf({"--out"}, positional), "--out: missing value (expected PATH)");
        EXPECT_EQ(errorOf({"-o", "--flag"}, positional), "-o: missing value (expected PATH)");
        EXPECT_EQ(errorOf({"--flag=1"}, positional), "--flag: takes no value, got \"1\"");
        EXPECT_EQ(errorOf({"--pair=1"}, positional), "--pair: takes A B as separate arguments");
    }
    EXPECT_EQ(errorOf({"stray"}, false),
              "unexpected argument \"stray\" (options start with - or --; see --help)");
    EXPECT_EQ(errorOf({"--"}, false),
              "unexpected argument \"--\" (options start with - or --; see --help)");
}

TEST(CommandLine, HelpAskedBeforeDoubleDashOnly) {
    const std::vector<std::string_view> asked{"--bogus", "-h"}, after{"--", "--help"};
    EXPECT_TRUE(crystals::helpAsked(asked));
    EXPECT_FALSE(crystals::helpAsked(after));
}

TEST(CommandLine, HelpLinesFromTheRows) {
    EXPECT_EQ(crystals::optionHelp(kRows),
              "  -f, --flag      A flag.\n"
              "  -o, --out PATH  Where it goes.\n"
              "      --pair A B  Two values.\n");
}

}  // namespace
