// The crystals program headless on lavapipe under validation, as the render and effect tests
// run it: in a folder of the test's, which receives its picture and its log.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace crystals::test {

struct HeadlessRun {
    int status = -1;
    std::string log;            // stdout and stderr
    std::filesystem::path out;  // DIR/NAME.png
};

// The device of these runs: CRYSTALS_TEST_GPU (an index or part of a name, as --gpu takes it;
// scripts/gpu-check sets it), lavapipe ("llvmpipe") when unset or empty.
std::string testGpu();

// crystals --headless --validate --gpu testGpu() --size SIZE --out DIR/NAME.png ARGS..., run in
// DIR with its log in DIR/NAME.log.
HeadlessRun runHeadless(const std::filesystem::path& dir, const std::string& name,
                        const std::string& size, const std::vector<std::string>& args);

}  // namespace crystals::test
