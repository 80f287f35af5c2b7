#include "effects_support.hpp"

#include <gtest/gtest.h>

#include "golden_cases.hpp"

namespace fs = std::filesystem;

namespace crystals::test {

fs::path workDir() {
    const fs::path dir = fs::current_path() / "effects-work";
    fs::create_directories(dir);
    return dir;
}

std::string effect(const std::string& file) {
    return std::string(EFFECTS_DIR) + "/" + file;
}

RunResult runCrystals(const std::string& name, const std::vector<std::string>& args) {
    const fs::path out = workDir() / (name + ".png");
    std::vector<std::string> command = {CRYSTALS_BIN, "--headless", "--validate",
                                        "--gpu",      "llvmpipe",   "--size",
                                        "160x90",     "--out",      out.string()};
    command.insert(command.end(), args.begin(), args.end());
    const std::string log = (workDir() / (name + ".log")).string();
    RunResult run;
    run.status = runProgram(command, log);
    run.log = readFile(log);
    return run;
}

Image render(const std::string& name, const std::vector<std::string>& args) {
    const RunResult run = runCrystals(name, args);
    EXPECT_EQ(run.status, 0) << run.log;
    return loadPng(workDir() / (name + ".png"));
}

void expectMatch(const Image& actual, const Image& expected, const std::string& name,
                 const Tolerance& t) {
    const CompareResult r = compareImages(actual, expected, t);
    if (!r.passed)
        writeFailureImages(fs::current_path() / "effects-failures", name, actual, expected);
    EXPECT_TRUE(r.passed) << name << ": " << r.summary;
}

}  // namespace crystals::test
