#include "headless_run.hpp"

#include "support/process.hpp"

namespace crystals::test {

HeadlessRun runHeadless(const std::filesystem::path& dir, const std::string& name,
                        const std::string& size, const std::vector<std::string>& args) {
    HeadlessRun run;
    run.out = dir / (name + ".png");
    std::vector<std::string> command = {CRYSTALS_BIN, "--headless", "--validate",
                                        "--gpu",      "llvmpipe",   "--size",
                                        size,         "--out",      run.out.string()};
    command.insert(command.end(), args.begin(), args.end());
    const std::filesystem::path log = dir / (name + ".log");
    run.status = crystals::test::run(command, {.cwd = dir, .log = log});
    run.log = readFile(log);
    return run;
}

}  // namespace crystals::test
