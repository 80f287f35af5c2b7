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

// A copy of the shaders `source` (the project's shaders/) in DIR/shaders whose skybox.frag keeps
// its sample in a variable first: the same picture from other SPIR-V, so that the renderer does not
// take it for the built-in program and the device draws the sky even on a CPU device
// (render/passes/host_sky_frames). Given as --shader-dir.
std::filesystem::path deviceSkyShaders(const std::filesystem::path& dir,
                                       const std::filesystem::path& source);

}  // namespace crystals::test
