// Tests that run a program in a temporary folder of their own (kept when the test fails), each
// run's stdout and stderr in one log file there, read back whole.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace crystals::test {

struct Result {
    int status;
    std::string output;  // stdout and stderr
};

class LoggedRuns : public testing::Test {
  protected:
    const std::filesystem::path& work() const { return dir_.path(); }

    // `argv` in the test's folder (options.cwd and options.log are set here), its output in the
    // next runN.log.
    Result runLogged(const std::vector<std::string>& argv, SpawnOptions options = {}) {
        const std::filesystem::path log = work() / ("run" + std::to_string(runs_++) + ".log");
        options.cwd = work();
        options.log = log;
        const int status = run(argv, options);
        return {status, readFile(log)};
    }

  private:
    TempDir dir_;
    int runs_ = 0;
};

}  // namespace crystals::test
