#include "headless_run.hpp"

#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "support/process.hpp"

namespace crystals::test {

std::string testGpu() {
    const char* gpu = std::getenv("CRYSTALS_TEST_GPU");
    return gpu && *gpu ? gpu : "llvmpipe";
}

HeadlessRun runHeadless(const std::filesystem::path& dir, const std::string& name,
                        const std::string& size, const std::vector<std::string>& args) {
    HeadlessRun run;
    run.out = dir / (name + ".png");
    std::vector<std::string> command = {CRYSTALS_BIN, "--headless", "--validate",
                                        "--gpu",      testGpu(),    "--size",
                                        size,         "--out",      run.out.string()};
    command.insert(command.end(), args.begin(), args.end());
    const std::filesystem::path log = dir / (name + ".log");
    run.status = crystals::test::run(command, {.cwd = dir, .log = log});
    run.log = readFile(log);
    return run;
}

std::filesystem::path deviceSkyShaders(const std::filesystem::path& dir,
                                       const std::filesystem::path& source) {
    const std::filesystem::path shaders = dir / "shaders";
    std::filesystem::copy(source, shaders, std::filesystem::copy_options::recursive);
    const std::filesystem::path sky = shaders / "scene" / "skybox.frag";
    std::string text = readFile(sky);
    const std::string line = "FragColor = textureLod(skybox, direction, skyLod);";
    const size_t at = text.find(line);
    if (at == std::string::npos)
        throw std::runtime_error(sky.string() + ": no line \"" + line + "\" to rewrite");
    text.replace(at, line.size(),
                 "vec4 sky = textureLod(skybox, direction, skyLod);\n    FragColor = sky;");
    std::ofstream(sky) << text;
    return shaders;
}

}  // namespace crystals::test
