// --uniform [EFFECT:]NAME=VALUE sets an effect's own uniforms (they were always zero): a
// headless render of tint.frag (tint * gain as its colour) against the colour expected, the
// EFFECT: form picking one of two effects, and each misfit a usage error (exit 2) naming the
// setting and what was expected, with no image written.
#include <gtest/gtest.h>

#include "effects_support.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

class UniformOption : public EffectsTest {
  protected:
    // The colour of a pixel of the render, 0..255.
    std::array<int, 3> colour(const std::string& name, const std::vector<std::string>& args) {
        const Image image = render(name, args);
        if (image.rgba.empty()) return {-1, -1, -1};
        const uint8_t* p = pixel(image, 80, 45);
        return {p[0], p[1], p[2]};
    }
    void expectUsageError(const std::vector<std::string>& args, const std::string& message) {
        const RunResult r = runCrystals("refused", args);
        EXPECT_EQ(r.status, 2) << r.log;
        EXPECT_CONTAINS(r.log, "crystals: --uniform" + message);
        EXPECT_FALSE(fs::exists(workDir() / "refused.png"));
    }
};

void expectNear(const std::array<int, 3>& got, const std::array<double, 3>& expected) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c] * 255.0, 1.0) << "component " << c;
}

TEST_F(UniformOption, SetsTheEffectsOwnUniforms) {
    const std::string fx = effect("tint.frag");
    expectNear(colour("unset", {"--effect", fx}), {0, 0, 0});
    expectNear(
        colour("set", {"--effect", fx, "--uniform", "tint=0.2,0.4,1", "--uniform", "gain=0.5"}),
        {0.1, 0.2, 0.5});
}

// Two effects declare gain: without EFFECT both get it, with it only the one named.
TEST_F(UniformOption, EffectPicksOneOfTwo) {
    const fs::path second = workDir() / "second.frag";
    fs::copy_file(effect("tint.frag"), second);
    const std::vector<std::string> chain = {"--effect",      effect("tint.frag"), "--effect",
                                            second.string(), "--uniform",         "tint=1,1,1",
                                            "--uniform",     "gain=0.25"};
    expectNear(colour("both", chain), {0.25, 0.25, 0.25});
    std::vector<std::string> picked = chain;
    picked.insert(picked.end(), {"--uniform", effect("tint.frag") + ":gain=1"});
    expectNear(colour("first", picked), {0.25, 0.25, 0.25});  // the second draws last
    picked.insert(picked.end(), {"--uniform", second.string() + ":gain=0.75"});
    expectNear(colour("second", picked), {0.75, 0.75, 0.75});
}

TEST_F(UniformOption, MisfitsAreUsageErrors) {
    const std::string fx = effect("tint.frag");
    expectUsageError({"--effect", fx, "--uniform", "gian=1"},
                     " gian=1: no effect of the chain declares a uniform gian (one declared but "
                     "unused is compiled out); own uniforms: " +
                         fx + ": vec3 tint, float gain");
    expectUsageError({"--effect", fx, "--uniform", "tint=1"},
                     " tint=1: tint is a vec3 in " + fx + ": expected 3 numbers, got 1");
    expectUsageError({"--effect", fx, "--uniform", "blur:gain=1"},
                     " blur:gain=1: no effect of the chain is named blur (the chain: " + fx + ")");
    expectUsageError({"--effects", "blur", "--uniform", "gain=1"},
                     " gain=1: no effect of the chain declares a uniform gain (one declared but "
                     "unused is compiled out); own uniforms: blur: none");
    expectUsageError({"--effect", fx, "--uniform", "gain=nan"},
                     ": expected [EFFECT:]NAME=VALUE, VALUE 1 to 4 finite numbers");
    expectUsageError({"--effect", fx, "--uniform", "time=1"}, " time=1: time is set by the engine");
}

}  // namespace
