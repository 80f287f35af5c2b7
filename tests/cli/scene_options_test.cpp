// The command line's options for the scene: --events and their errors, --effects (files and
// names), --shader-dir, --turn, --camera, --fov, --msaa.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/options.hpp"
#include "render/programs/builtin_effects.hpp"
#include "support/expect_contains.hpp"
#include "support/parse_options.hpp"

namespace crystals {
namespace {

using test::errorOf;
using test::parse;

TEST(Options, Events) {
    const Options o = parse({"--events", "F@0,g@12,H@30"});
    ASSERT_EQ(o.events.size(), 3u);
    EXPECT_EQ(o.events[0].key, 'F');
    EXPECT_EQ(o.events[0].frame, 0u);
    EXPECT_EQ(o.events[1].key, 'G');
    EXPECT_EQ(o.events[1].frame, 12u);
    EXPECT_EQ(o.events[2].key, 'H');
    EXPECT_EQ(o.events[2].frame, 30u);
    // Sorted by frame, stably; repeated keys are kept (the animation ignores a retrigger).
    const Options s = parse({"--events=h@9, F@3,G@3,f@3"});
    ASSERT_EQ(s.events.size(), 4u);
    EXPECT_EQ(s.events[0].key, 'F');
    EXPECT_EQ(s.events[1].key, 'G');
    EXPECT_EQ(s.events[2].key, 'F');
    EXPECT_EQ(s.events[3].key, 'H');
    EXPECT_EQ(s.events[3].frame, 9u);
}

TEST(Options, Effects) {
    using Kind = EffectEntry::Kind;
    EXPECT_EQ(parse({"--effects", "blur"}).effects, std::vector<std::string>{"blur"});
    EXPECT_EQ(parse({"--effects=invert,blur,invert,copy"}).effects,
              (std::vector<std::string>{"invert", "blur", "invert", "copy"}));
    EXPECT_TRUE(parse({"--effects", "blur", "--effects", "none"}).effects.empty());
    EXPECT_TRUE(parse({"--effects", "blur", "--effects", "none"}).chain.empty());
    // Names are checked at load time (the --assets archive may hold more): any name is parsed.
    EXPECT_EQ(parse({"--effects", "blur,sepia"}).chain,
              (std::vector<EffectEntry>{{Kind::Named, "blur"}, {Kind::Named, "sepia"}}));
    EXPECT_CONTAINS(errorOf({"--effects", "blur,none"}), "--effects: \"none\" must stand alone");
    const std::string empty = errorOf({"--effects", "blur,"});
    EXPECT_CONTAINS(empty, "--effects: bad effect name \"\"");
    for (const char* name : builtinEffectNames()) EXPECT_CONTAINS(empty, name);
    EXPECT_CONTAINS(errorOf({"--effects", "a b"}), "bad effect name \"a b\"");
}

TEST(Options, ShaderDir) {
    EXPECT_FALSE(parse({}).shaderDir);
    EXPECT_EQ(parse({"--shader-dir", "shaders"}).shaderDir, std::optional<std::string>("shaders"));
    EXPECT_CONTAINS(errorOf({"--shader-dir="}), "--shader-dir: expected");
}

TEST(Options, EffectNames) {
    const auto names = builtinEffectNames();
    ASSERT_EQ(names.size(), 3u);
    EXPECT_STREQ(names[0], "copy");
    EXPECT_STREQ(names[1], "invert");
    EXPECT_STREQ(names[2], "blur");
}

// --turn DX:DY: a drag's pixels, each frame; headless only.
TEST(Options, Turn) {
    EXPECT_FALSE(parse({"--headless"}).turn);
    EXPECT_EQ(*parse({"--headless", "--turn", "3:1"}).turn, glm::ivec2(3, 1));
    EXPECT_EQ(*parse({"--benchmark", "--turn=-40:0"}).turn, glm::ivec2(-40, 0));
    for (const char* bad : {"3", "3:", "a:1", "1:2:3", "70000:0"})
        EXPECT_CONTAINS(errorOf({"--headless", "--turn", bad}), "--turn: expected DX:DY");
    EXPECT_CONTAINS(errorOf({"--turn", "3:1"}), "--turn: for --headless and --benchmark runs");
}

TEST(Options, Camera) {
    const Options o = parse({"--camera", "-1.5,1.3,-0.81:0.7,-0.5,0.5"});
    ASSERT_TRUE(o.camera);
    EXPECT_EQ(o.camera->position, glm::vec3(-1.5f, 1.3f, -0.81f));
    EXPECT_EQ(o.camera->direction, glm::vec3(0.7f, -0.5f, 0.5f));
    EXPECT_EQ(parse({"--camera=0,0,5:0,0,-1"}).camera->position, glm::vec3(0, 0, 5));
    for (const char* bad :
         {"0,0,0:0,0,0", "1,2:0,0,1", "1,2,3", "1,2,3:4,5,6:7,8,9", "1,2,3:0,0,inf",
          "nan,0,0:1,0,0", "a,b,c:1,0,0", "1,2,3:1,0,", "1,2,3,4:1,0,0", "1e39,0,0:1,0,0"}) {
        const std::string e = errorOf({"--camera", bad});
        EXPECT_CONTAINS(e, "--camera: expected X,Y,Z:DX,DY,DZ");
        EXPECT_CONTAINS(e, bad);
    }
    // Directions too short to normalise are refused, not turned into NaN.
    for (const char* tiny : {"0,0,5:1e-30,0,0", "0,0,5:0,-1e-7,0"}) {
        const std::string e = errorOf({"--camera", tiny});
        EXPECT_CONTAINS(e, "--camera: expected a direction DX,DY,DZ of length at least 1e-6");
        EXPECT_CONTAINS(e, tiny);
    }
    EXPECT_TRUE(parse({"--camera", "0,3,0:0,-1,0"}).camera);
    // The camera's sphere: radius 9, as the window's moves keep it.
    EXPECT_TRUE(parse({"--camera", "9,0,0:-1,0,0"}).camera);
    EXPECT_TRUE(parse({"--camera", "0,-5.196,5.196:0,1,-1"}).camera);
    for (const char* outside : {"9.01,0,0:-1,0,0", "6,6,6:1,0,0", "0,0,-1e30:0,0,1"}) {
        const std::string e = errorOf({"--camera", outside});
        EXPECT_CONTAINS(e, "--camera: expected a position X,Y,Z at most 9 from the origin");
        EXPECT_CONTAINS(e, outside);
    }
}

TEST(Options, Fov) {
    EXPECT_FLOAT_EQ(parse({}).fovDegrees, 58.3f);
    EXPECT_FLOAT_EQ(parse({"--fov", "45"}).fovDegrees, 45.0f);
    EXPECT_FLOAT_EQ(parse({"--fov=179.5"}).fovDegrees, 179.5f);
    for (const char* bad : {"0", "180", "-10", "200", "abc", "nan", "inf", "45deg", ""}) {
        const std::string e = errorOf({"--fov", bad});
        EXPECT_CONTAINS(e, "--fov: expected degrees in (0, 180)");
        EXPECT_CONTAINS(e, std::string("got \"") + bad + "\"");
    }
}

TEST(Options, Msaa) {
    EXPECT_EQ(parse({"--msaa", "0"}).msaa, 1u);
    EXPECT_EQ(parse({"--msaa", "1"}).msaa, 1u);
    EXPECT_EQ(parse({"--msaa", "4"}).msaa, 4u);
    EXPECT_EQ(parse({"-a", "8"}).msaa, 8u);
    EXPECT_EQ(parse({"-a", "64"}).msaa, 64u);
    EXPECT_EQ(parse({"--msaa=2"}).msaa, 2u);
    for (const char* bad : {"3", "6", "65", "128", "-1", "x"}) {
        const std::string e = errorOf({"--msaa", bad});
        EXPECT_CONTAINS(e, "--msaa: expected a sample count 0..64");
        EXPECT_CONTAINS(e, "power of two");
        EXPECT_CONTAINS(e, bad);
    }
    EXPECT_CONTAINS(errorOf({"-a", "12"}), "-a: expected a sample count 0..64");
}

}  // namespace
}  // namespace crystals
