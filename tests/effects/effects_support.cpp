#include "effects_support.hpp"

#include "headless_run.hpp"

namespace fs = std::filesystem;

namespace crystals::test {

std::string effect(const std::string& file) {
    return std::string(EFFECTS_DIR) + "/" + file;
}

RunResult runCrystals(const fs::path& dir, const std::string& name,
                      const std::vector<std::string>& args) {
    const HeadlessRun run = runHeadless(dir, name, "160x90", args);
    return {run.status, run.log};
}

Image render(const fs::path& dir, const std::string& name, const std::vector<std::string>& args) {
    const RunResult run = runCrystals(dir, name, args);
    EXPECT_EQ(run.status, 0) << run.log;
    return loadPng(dir / (name + ".png"));
}

void EffectsTest::expectMatch(const Image& actual, const Image& expected, const std::string& name,
                              const Tolerance& t) const {
    const CompareResult r = compareImages(actual, expected, t);
    if (!r.passed) writeFailureImages(workDir(), name, actual, expected);
    EXPECT_TRUE(r.passed) << name << ": " << r.summary;
}

}  // namespace crystals::test
