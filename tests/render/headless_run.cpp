#include "headless_run.hpp"

#include <cstdlib>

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

}  // namespace crystals::test
