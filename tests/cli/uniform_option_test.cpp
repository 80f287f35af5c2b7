// --uniform [EFFECT:]NAME=VALUE on the command line: the accepted forms, and each usage error
// the parser itself finds (the programs' checks are tests/effects/uniform_option_test.cpp).
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "cli/options.hpp"

namespace crystals {
namespace {

std::vector<UniformSetting> parse(std::initializer_list<const char*> args) {
    const std::vector<const char*> list(args);
    return parseOptions(list).uniforms;
}

std::string errorOf(const char* value) {
    const std::vector<const char*> list{"--uniform", value};
    try {
        parseOptions(list);
    } catch (const UsageError& e) {
        return e.what();
    }
    ADD_FAILURE() << "accepted: " << value;
    return {};
}

constexpr const char* kExpected =
    "--uniform: expected [EFFECT:]NAME=VALUE, VALUE 1 to 4 finite numbers separated by commas "
    "(gain=1.5, tint=0.2,0.4,1), got \"";

TEST(UniformOption, AFloatAndVectorsInOrder) {
    const auto u = parse({"--uniform", "gain=1.5", "--uniform=tint=0.2, 0.4,1", "--uniform",
                          "fx.frag:offset=-1,2,3,4"});
    ASSERT_EQ(u.size(), 3u);
    EXPECT_EQ(u[0], (UniformSetting{"", "gain", {1.5f}, "gain=1.5"}));
    EXPECT_EQ(u[1], (UniformSetting{"", "tint", {0.2f, 0.4f, 1.0f}, "tint=0.2, 0.4,1"}));
    EXPECT_EQ(u[2],
              (UniformSetting{"fx.frag", "offset", {-1, 2, 3, 4}, "fx.frag:offset=-1,2,3,4"}));
}

// EFFECT is everything before the last ':' of the left side, so a path may hold one.
TEST(UniformOption, AnEffectPathWithAColon) {
    const auto u = parse({"--uniform", "dir:a/fx.frag:gain=2"});
    ASSERT_EQ(u.size(), 1u);
    EXPECT_EQ(u[0].effect, "dir:a/fx.frag");
    EXPECT_EQ(u[0].name, "gain");
}

TEST(UniformOption, MalformedValuesAreRefused) {
    for (const char* bad : {"gain", "gain=", "=1", "gain=1,", "gain=a", "gain=1,2,3,4,5", ":gain=1",
                            "fx:=1", "2x=1", "gain=nan", "gain=inf", "gain=1e39", "ga-in=1"})
        EXPECT_EQ(errorOf(bad), std::string(kExpected) + bad + "\"");
}

TEST(UniformOption, TheEnginesOwnNamesAreRefused) {
    for (const char* name :
         {"time", "frame", "resolution", "mouse", "screenTexture", "depthTexture"}) {
        const std::string value = std::string(name) + "=1";
        EXPECT_EQ(errorOf(value.c_str()),
                  "--uniform " + value + ": " + name +
                      " is set by the engine (time, frame, resolution, mouse, screenTexture, "
                      "depthTexture); --uniform sets an effect's own uniforms");
    }
}

}  // namespace
}  // namespace crystals
