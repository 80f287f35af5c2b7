// The --script option of the window tests: its grammar, its order and its usage errors.
#include <gtest/gtest.h>

#include "cli/options.hpp"

namespace {

using crystals::ScriptStep;
using Kind = crystals::ScriptStep::Kind;

crystals::Options parse(std::vector<const char*> args) {
    return crystals::parseOptions(args);
}

TEST(ScriptOption, ParsesEveryKindInFrameOrder) {
    const auto o = parse({"--script",
                          "Escape@50,F@10,+Up@3,-Up@7,size=640x360@20,drag=-30:12@21,iconify@30,"
                          "restore@31,close@60,1@10"});
    ASSERT_EQ(o.script.size(), 10u);
    EXPECT_EQ(o.script[0].kind, Kind::Press);
    EXPECT_EQ(o.script[0].key, "Up");
    EXPECT_EQ(o.script[0].frame, 3u);
    EXPECT_EQ(o.script[1].kind, Kind::Release);
    EXPECT_EQ(o.script[2].key, "F");  // same frame: the written order stays
    EXPECT_EQ(o.script[3].key, "1");
    EXPECT_EQ(o.script[4].kind, Kind::Size);
    EXPECT_EQ(o.script[4].x, 640);
    EXPECT_EQ(o.script[4].y, 360);
    EXPECT_EQ(o.script[5].kind, Kind::Drag);
    EXPECT_EQ(o.script[5].x, -30);
    EXPECT_EQ(o.script[5].y, 12);
    EXPECT_EQ(o.script[6].kind, Kind::Iconify);
    EXPECT_EQ(o.script[7].kind, Kind::Restore);
    EXPECT_EQ(o.script[8].kind, Kind::Tap);
    EXPECT_EQ(o.script[8].key, "Escape");
    EXPECT_EQ(o.script[9].kind, Kind::Close);
    EXPECT_TRUE(parse({}).script.empty());
}

TEST(ScriptOption, BadItemsAreUsageErrors) {
    for (const char* bad : {"F", "F@", "@3", "F@-1", "Home@1", "f@1", "size=0x10@1", "size=10@1",
                            "drag=1@2", "F@1,,G@2", "+@1", "iconify"}) {
        try {
            parse({"--script", bad});
            ADD_FAILURE() << bad << " was accepted";
        } catch (const crystals::UsageError& e) {
            EXPECT_NE(std::string(e.what()).find("--script"), std::string::npos) << e.what();
        }
    }
}

TEST(ScriptOption, IsListedInTheHelp) {
    EXPECT_NE(crystals::usageText().find("--script LIST"), std::string::npos);
}

}  // namespace
