// An effect's own uniforms (render/programs/effect_uniforms): which uniforms they are, --uniform
// settings checked against the programs (each refusal names the setting and what was
// expected, and changes nothing), and their values carried over a hot reload.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "render/programs/effect_uniforms.hpp"

namespace crystals {
namespace {

using glsl::UniformType;

glsl::Reflection program(std::vector<glsl::Uniform> uniforms) {
    glsl::Reflection r;
    r.uniformBlockSize = 64;
    r.uniforms = std::move(uniforms);
    return r;
}

const glsl::Reflection kFx = program({{"time", UniformType::Float, 0, 4, 1, 0},
                                      {"gain", UniformType::Float, 4, 4, 1, 0},
                                      {"steps", UniformType::Int, 8, 4, 1, 0},
                                      {"tint", UniformType::Vec3, 16, 12, 1, 0},
                                      {"weights", UniformType::Float, 32, 32, 2, 16}});
const glsl::Reflection kOther = program({{"gain", UniformType::Float, 0, 4, 1, 0}});

struct Chain {
    std::string fxLabel = "fx.frag", otherLabel = "other.frag";
    std::vector<OwnUniform> fx = ownUniformsOf(kFx), other = ownUniformsOf(kOther);
    std::vector<EffectUniforms> effects() {
        return {{&fxLabel, &kFx, &fx}, {&otherLabel, &kOther, &other}};
    }
};

std::string refusal(Chain& chain, const UniformSetting& s) {
    const std::vector<UniformSetting> settings{s};
    const std::vector<OwnUniform> fx = chain.fx, other = chain.other;
    try {
        applyUniformSettings(settings, chain.effects());
    } catch (const UniformSettingError& e) {
        EXPECT_EQ(chain.fx, fx) << "changed though refused";
        EXPECT_EQ(chain.other, other) << "changed though refused";
        return e.what();
    }
    ADD_FAILURE() << "accepted: " << s.text;
    return {};
}

TEST(EffectUniforms, OwnUniformsAreTheSettableOnesTheEngineDoesNotFill) {
    const std::vector<OwnUniform> own = ownUniformsOf(kFx);
    ASSERT_EQ(own.size(), 2u);
    EXPECT_EQ(own[0].name, "gain");
    EXPECT_EQ(own[0].components, 1u);
    EXPECT_EQ(own[1].name, "tint");
    EXPECT_EQ(own[1].components, 3u);
}

TEST(EffectUniforms, ANameSetsEveryEffectDeclaringIt) {
    Chain chain;
    const std::vector<UniformSetting> settings{{"", "gain", {2.0f}, "gain=2"},
                                               {"fx.frag", "tint", {0.1f, 0.2f, 0.3f}, "t"}};
    applyUniformSettings(settings, chain.effects());
    EXPECT_EQ(chain.fx[0], (OwnUniform{"gain", 1, {2.0f}, {2.0f}, true, "gain=2"}));
    EXPECT_EQ(chain.other[0], (OwnUniform{"gain", 1, {2.0f}, {2.0f}, true, "gain=2"}));
    EXPECT_EQ(chain.fx[1],
              (OwnUniform{"tint", 3, {0.1f, 0.2f, 0.3f}, {0.1f, 0.2f, 0.3f}, true, "t"}));
}

TEST(EffectUniforms, EffectPicksOne) {
    Chain chain;
    const std::vector<UniformSetting> settings{{"other.frag", "gain", {3.0f}, "other.frag:gain=3"}};
    applyUniformSettings(settings, chain.effects());
    EXPECT_FALSE(chain.fx[0].given);
    EXPECT_EQ(chain.other[0].value[0], 3.0f);
}

TEST(EffectUniforms, MisfitsAreRefusedNamingWhatWasExpected) {
    Chain chain;
    EXPECT_EQ(refusal(chain, {"", "gian", {1.0f}, "gian=1"}),
              "gian=1: no effect of the chain declares a uniform gian (one declared but unused "
              "is compiled out); own uniforms: fx.frag: float gain, int steps, vec3 tint, "
              "float[2] weights; other.frag: float gain");
    EXPECT_EQ(refusal(chain, {"fx.frag", "tint", {1.0f, 2.0f}, "fx.frag:tint=1,2"}),
              "fx.frag:tint=1,2: tint is a vec3 in fx.frag: expected 3 numbers, got 2");
    EXPECT_EQ(refusal(chain, {"", "steps", {4.0f}, "steps=4"}),
              "steps=4: steps is declared as int in fx.frag; --uniform sets float and vec2 to "
              "vec4 uniforms");
    EXPECT_EQ(refusal(chain, {"", "weights", {4.0f}, "weights=4"}),
              "weights=4: weights is declared as float[2] in fx.frag; --uniform sets float and "
              "vec2 to vec4 uniforms");
    EXPECT_EQ(refusal(chain, {"blur", "gain", {1.0f}, "blur:gain=1"}),
              "blur:gain=1: no effect of the chain is named blur (the chain: fx.frag, "
              "other.frag)");
    EXPECT_EQ(refusal(chain, {"other.frag", "tint", {1, 1, 1}, "other.frag:tint=1,1,1"}),
              "other.frag:tint=1,1,1: other.frag declares no uniform tint (one declared but "
              "unused is compiled out); own uniforms: fx.frag: float gain, int steps, vec3 tint, "
              "float[2] weights; other.frag: float gain");
}

// A refusal after an accepted setting in the same list changes nothing either.
TEST(EffectUniforms, NothingChangesWhenALaterSettingIsRefused) {
    Chain chain;
    const std::vector<UniformSetting> settings{{"", "gain", {2.0f}, "gain=2"},
                                               {"", "gian", {1.0f}, "gian=1"}};
    EXPECT_THROW(applyUniformSettings(settings, chain.effects()), UniformSettingError);
    EXPECT_FALSE(chain.fx[0].given);
    EXPECT_FALSE(chain.other[0].given);
}

TEST(EffectUniforms, AReloadKeepsTheValuesOfUniformsStillDeclared) {
    std::vector<OwnUniform> old = ownUniformsOf(kFx);
    old[0] = {"gain", 1, {2.5f}, {2.0f}, true, "gain=2"};
    old[1] = {"tint", 3, {1, 2, 3}};  // moved by a slider, not set by --uniform
    const glsl::Reflection reloaded = program({{"gain", UniformType::Float, 0, 4, 1, 0},
                                               {"tint", UniformType::Vec4, 16, 16, 1, 0},
                                               {"bias", UniformType::Float, 32, 4, 1, 0}});
    const std::vector<OwnUniform> now = carryOver(old, reloaded);
    ASSERT_EQ(now.size(), 3u);
    EXPECT_EQ(now[0], old[0]);
    EXPECT_EQ(now[1], (OwnUniform{"tint", 4}));  // now a vec4: another uniform, from zero
    EXPECT_EQ(now[2], (OwnUniform{"bias", 1}));
}

// A reload never drops a --uniform value: one whose uniform is now of another type, or gone,
// is refused naming the setting, its type and what the new program declares.
TEST(EffectUniforms, AReloadThatWouldDropAValueIsRefused) {
    std::vector<OwnUniform> old = ownUniformsOf(kFx);
    old[1] = {"tint", 3, {1, 0, 0}, {1, 0, 0}, true, "tint=1,0,0"};
    const auto refusal = [&](const glsl::Reflection& reloaded) -> std::string {
        try {
            carryOver(old, reloaded);
        } catch (const Error& e) {
            return e.what();
        }
        return "accepted";
    };
    const std::string kept =
        ": a reload keeps every --uniform value, so this one is refused (restart with a "
        "--uniform that fits the new program)";
    EXPECT_EQ(
        refusal(program({{"tint", UniformType::Vec2, 0, 8, 1, 0}})),
        "--uniform tint=1,0,0 sets a vec3, and the reloaded program declares vec2 tint" + kept);
    EXPECT_EQ(
        refusal(program({{"tint", UniformType::Vec3, 0, 48, 3, 16}})),
        "--uniform tint=1,0,0 sets a vec3, and the reloaded program declares vec3[3] tint" + kept);
    EXPECT_EQ(refusal(program({{"gain", UniformType::Float, 0, 4, 1, 0}})),
              "--uniform tint=1,0,0 sets a vec3, and the reloaded program no longer declares "
              "tint (or it is unused and compiled out)" +
                  kept);
    EXPECT_EQ(carryOver(old, kFx)[1], old[1]);
}

// What nothing fills: neither the engine (time) nor a --uniform (gain); once per reload only
// what the reload adds or changes.
TEST(EffectUniforms, UnfilledAreWhatNothingFills) {
    std::vector<OwnUniform> own = ownUniformsOf(kFx);
    glsl::Reflection fx = kFx;
    fx.samplers = {{"screenTexture", glsl::SamplerKind::Sampler2D, 1},
                   {"noise", glsl::SamplerKind::Sampler2D, 2}};
    EXPECT_EQ(unfilledOf(fx, own),
              "float gain, int steps, vec3 tint, float[2] weights, sampler2D noise");
    own[0].given = true;
    own[1].given = true;
    EXPECT_EQ(unfilledOf(fx, own), "int steps, float[2] weights, sampler2D noise");
    EXPECT_EQ(unfilledOf(fx, own, &fx), "");
    glsl::Reflection reloaded = fx;
    reloaded.uniforms[2].type = UniformType::Vec2;  // steps, now a vec2
    reloaded.uniforms.push_back({"bias", UniformType::Float, 48, 4, 1, 0});
    EXPECT_EQ(unfilledOf(reloaded, own, &fx), "vec2 steps, float bias");
}

}  // namespace
}  // namespace crystals
