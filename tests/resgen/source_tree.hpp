// The source tree the resgen command tests (cli_test and its neighbours) pack, in a temporary
// folder of the test's own, and resgen run in that folder.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "tool_support.hpp"

namespace resgentest {

// A source tree: in/a.txt, in/sub/b.bin, in/empty.
struct Fixture : ::testing::Test {
    TempDir dir;
    void SetUp() override {
        writeFile(dir / "in/a.txt", "alpha\n");
        writeFile(dir / "in/sub/b.bin", restest::randomBytes(200'000, 9));
        writeFile(dir / "in/empty", std::string_view{});
    }
    restest::RunResult pack(std::vector<std::string> args) {
        args.insert(args.begin(), resgen);
        return run(args, dir.path());
    }
};

}  // namespace resgentest
