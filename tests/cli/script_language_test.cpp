// The --script language: each kind of step, frame order, and the message of a bad item.
#include <gtest/gtest.h>

#include <cstdint>
#include <iterator>
#include <string>
#include <vector>

#include "cli/script_language.hpp"
#include "cli/usage_error.hpp"

namespace crystals {
namespace {

using Kind = ScriptStep::Kind;

std::string errorOf(std::string_view script) {
    try {
        parseScript(script, "--script");
    } catch (const UsageError& e) {
        return e.what();
    }
    ADD_FAILURE() << "accepted: " << script;
    return {};
}

TEST(ScriptLanguage, KeysTapPressAndRelease) {
    const auto steps = parseScript("F@10,+Left@11,-Left@20,Escape@41", "--script");
    struct Expected {
        Kind kind;
        const char* key;
        uint32_t frame;
    };
    const Expected expected[] = {{Kind::Tap, "F", 10},
                                 {Kind::Press, "Left", 11},
                                 {Kind::Release, "Left", 20},
                                 {Kind::Tap, "Escape", 41}};
    ASSERT_EQ(steps.size(), std::size(expected));
    for (size_t i = 0; i < steps.size(); ++i) {
        SCOPED_TRACE("step " + std::to_string(i));
        EXPECT_EQ(steps[i].kind, expected[i].kind);
        EXPECT_EQ(steps[i].key, expected[i].key);
        EXPECT_EQ(steps[i].frame, expected[i].frame);
    }
}

TEST(ScriptLanguage, SizeDragAndWindowActions) {
    const auto steps =
        parseScript("size=640x360@1, drag=-10:20@2 ,iconify@3,restore@4,close@5", "--script");
    ASSERT_EQ(steps.size(), 5u);
    EXPECT_EQ(steps[0].kind, Kind::Size);
    EXPECT_EQ(steps[0].x, 640);
    EXPECT_EQ(steps[0].y, 360);
    EXPECT_EQ(steps[1].kind, Kind::Drag);
    EXPECT_EQ(steps[1].x, -10);
    EXPECT_EQ(steps[1].y, 20);
    EXPECT_EQ(steps[1].frame, 2u);
    EXPECT_EQ(steps[2].kind, Kind::Iconify);
    EXPECT_EQ(steps[3].kind, Kind::Restore);
    EXPECT_EQ(steps[4].kind, Kind::Close);
    EXPECT_EQ(steps[4].frame, 5u);
}

TEST(ScriptLanguage, StepsAreInFrameOrderStable) {
    const auto steps = parseScript("G@5,F@2,H@2,A@0,B@4294967295", "--script");
    std::vector<std::string> keys;
    for (const ScriptStep& s : steps) keys.push_back(s.key);
    EXPECT_EQ(keys, (std::vector<std::string>{"A", "F", "H", "G", "B"}));
    EXPECT_EQ(steps.back().frame, 4294967295u);
}

TEST(ScriptLanguage, EveryKeyNameIsAccepted) {
    for (const char* key : {"A", "Z", "0", "9", "Escape", "F11", "F12", "Up", "Down", "Left",
                            "Right", "Space", "Enter", "Tab"}) {
        const auto steps = parseScript(std::string(key) + "@1", "--script");
        ASSERT_EQ(steps.size(), 1u) << key;
        EXPECT_EQ(steps[0].key, key);
    }
}

TEST(ScriptLanguage, BadItemsNameTheOptionAndTheItem) {
    for (const char* bad : {"", "F", "F@", "@3", "F@x", "F@-1", "F@4294967296", "f@1", "Foo@1",
                            "F1@1", "+@1", "size=0x10@1", "size=65537x10@1", "size=640@1",
                            "drag=1@1", "drag=65537:0@1", "iconify=1@1", "F@1@2"}) {
        const std::string e = errorOf(std::string("A@0,") + bad);
        EXPECT_EQ(
            e.rfind(std::string("--script: bad item \"") + bad + "\": expected ACTION@FRAME", 0),
            0u)
            << bad << ": " << e;
    }
    EXPECT_NE(errorOf("Foo@1").find("size=WxH, drag=DX:DY, iconify, restore or close"),
              std::string::npos);
    try {
        parseScript("Foo@1", "-x");
        FAIL() << "accepted";
    } catch (const UsageError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("-x: bad item \"Foo@1\"", 0), 0u);
    }
}

}  // namespace
}  // namespace crystals
