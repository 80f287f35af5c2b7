#include "effects_support.hpp"

#include <algorithm>
#include <fstream>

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

void saveAtomically(const fs::path& path, const std::string& text) {
    const fs::path temp = path.string() + ".tmp";
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        out << text;
    }
    fs::rename(temp, path);
}

int lastFrame(const fs::path& dir) {
    int last = -1;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (n.size() == 11 && n[0] == 'f' && n.substr(7) == ".png")
            last = std::max(last, std::stoi(n.substr(1, 6)));
    }
    return last;
}

}  // namespace crystals::test
